#include "platform/glx/configs.h"

#include <GL/glx.h>

#include <algorithm>
#include <map>

#include "framebuffer/multisample.h"
#include "state/limits.h"

namespace utahgl::glx {
namespace {

constexpr int kDontCare = static_cast<int>(GLX_DONT_CARE);
using x11::kChannelBits;

}  // namespace

bool attribute(const FBConfig& c, int attribute, int& value) {
  switch (attribute) {
    case GLX_USE_GL:
    case GLX_RGBA:
    case GLX_X_RENDERABLE: value = True; return true;
    case GLX_FBCONFIG_ID: value = c.id; return true;
    case GLX_BUFFER_SIZE: value = 3 * kChannelBits + c.alpha_size; return true;
    case GLX_LEVEL:
    case GLX_STEREO:
    case GLX_AUX_BUFFERS:
    case GLX_TRANSPARENT_INDEX_VALUE:
    case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE:
    case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE: value = 0; return true;
    case GLX_DOUBLEBUFFER: value = c.double_buffer ? True : False; return true;
    case GLX_SAMPLE_BUFFERS: value = c.samples > 0 ? 1 : 0; return true;
    case GLX_SAMPLES: value = c.samples; return true;
    case GLX_RED_SIZE:
    case GLX_GREEN_SIZE:
    case GLX_BLUE_SIZE: value = kChannelBits; return true;
    case GLX_ALPHA_SIZE: value = c.alpha_size; return true;
    case GLX_DEPTH_SIZE: value = c.depth_size; return true;
    case GLX_STENCIL_SIZE: value = c.stencil_size; return true;
    case GLX_ACCUM_RED_SIZE:
    case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE: value = c.accum_size; return true;
    case GLX_RENDER_TYPE: value = GLX_RGBA_BIT; return true;
    case GLX_DRAWABLE_TYPE: value = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT; return true;
    case GLX_VISUAL_ID: value = static_cast<int>(c.visual_id); return true;
    case GLX_X_VISUAL_TYPE: value = GLX_TRUE_COLOR; return true;
    case GLX_CONFIG_CAVEAT: value = c.accum_size > 0 ? GLX_SLOW_CONFIG : GLX_NONE; return true;
    case GLX_TRANSPARENT_TYPE: value = GLX_NONE; return true;
    case GLX_MAX_PBUFFER_WIDTH:
    case GLX_MAX_PBUFFER_HEIGHT: value = kMaxFramebufferDim; return true;
    case GLX_MAX_PBUFFER_PIXELS: value = kMaxFramebufferDim * kMaxFramebufferDim; return true;
    default: return false;
  }
}

namespace {

enum class Match { kMinimum, kExact, kMask, kIgnore };

struct Criterion {
  int attribute;
  int default_value;
  Match match;
};

// GLX 1.4 table 3.4: defaults and how each attribute is matched.
constexpr Criterion kCriteria[] = {
    {GLX_FBCONFIG_ID, kDontCare, Match::kExact},
    {GLX_BUFFER_SIZE, 0, Match::kMinimum},
    {GLX_LEVEL, 0, Match::kExact},
    {GLX_DOUBLEBUFFER, kDontCare, Match::kExact},
    {GLX_STEREO, False, Match::kExact},
    {GLX_AUX_BUFFERS, 0, Match::kMinimum},
    {GLX_RED_SIZE, 0, Match::kMinimum},
    {GLX_GREEN_SIZE, 0, Match::kMinimum},
    {GLX_BLUE_SIZE, 0, Match::kMinimum},
    {GLX_ALPHA_SIZE, 0, Match::kMinimum},
    {GLX_DEPTH_SIZE, 0, Match::kMinimum},
    {GLX_STENCIL_SIZE, 0, Match::kMinimum},
    {GLX_ACCUM_RED_SIZE, 0, Match::kMinimum},
    {GLX_ACCUM_GREEN_SIZE, 0, Match::kMinimum},
    {GLX_ACCUM_BLUE_SIZE, 0, Match::kMinimum},
    {GLX_ACCUM_ALPHA_SIZE, 0, Match::kMinimum},
    {GLX_RENDER_TYPE, GLX_RGBA_BIT, Match::kMask},
    {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, Match::kMask},
    {GLX_X_RENDERABLE, kDontCare, Match::kExact},
    {GLX_X_VISUAL_TYPE, kDontCare, Match::kExact},
    {GLX_CONFIG_CAVEAT, kDontCare, Match::kExact},
    {GLX_TRANSPARENT_TYPE, GLX_NONE, Match::kExact},
    {GLX_TRANSPARENT_INDEX_VALUE, kDontCare, Match::kExact},
    {GLX_TRANSPARENT_RED_VALUE, kDontCare, Match::kExact},
    {GLX_TRANSPARENT_GREEN_VALUE, kDontCare, Match::kExact},
    {GLX_TRANSPARENT_BLUE_VALUE, kDontCare, Match::kExact},
    {GLX_TRANSPARENT_ALPHA_VALUE, kDontCare, Match::kExact},
    {GLX_SAMPLE_BUFFERS, 0, Match::kMinimum},
    {GLX_SAMPLES, 0, Match::kMinimum},
    {GLX_VISUAL_ID, kDontCare, Match::kIgnore},
    {GLX_MAX_PBUFFER_WIDTH, kDontCare, Match::kIgnore},
    {GLX_MAX_PBUFFER_HEIGHT, kDontCare, Match::kIgnore},
    {GLX_MAX_PBUFFER_PIXELS, kDontCare, Match::kIgnore},
};

using Request = std::map<int, int>;

bool parse_request(const int* attribs, Request& r) {
  for (const Criterion& c : kCriteria) r[c.attribute] = c.default_value;
  for (const int* p = attribs; p && p[0] != None; p += 2) {
    if (!r.contains(p[0])) return false;
    r[p[0]] = p[1];
  }
  return true;
}

bool matches(const FBConfig& config, const Request& r) {
  const int id = r.at(GLX_FBCONFIG_ID);
  if (id != kDontCare) return config.id == id;  // §3.3.3: all else is ignored
  for (const Criterion& c : kCriteria) {
    const int want = r.at(c.attribute);
    int have = 0;
    if (want == kDontCare || c.match == Match::kIgnore) continue;
    attribute(config, c.attribute, have);
    if (c.match == Match::kMinimum && have < want) return false;
    if (c.match == Match::kExact && have != want) return false;
    if (c.match == Match::kMask && (have & want) != want) return false;
  }
  return true;
}

int requested_sum(const FBConfig& config, const Request& r, std::initializer_list<int> attributes) {
  int sum = 0;
  for (int a : attributes) {
    const int want = r.at(a);
    int have = 0;
    if (want != kDontCare && want > 0 && attribute(config, a, have)) sum += have;
  }
  return sum;
}

// §3.3.3's sort, rule by rule: no caveat before GLX_SLOW_CONFIG (1), more
// requested colour bits (2: a component asked as 0 or GLX_DONT_CARE is not
// counted), the smaller GLX_BUFFER_SIZE (3: without alpha before with it
// when alpha is not asked for), single-buffered before double-buffered (4),
// fewer sample buffers, then fewer samples (GLX 1.4's rules after 5), more
// depth (6), less stencil (7), more requested accumulation bits (8), then the
// smaller ID. Auxiliary buffers (5) and the visual type (9) are equal in
// every configuration offered.
auto sort_key(const FBConfig& c, const Request& r) {
  int caveat = GLX_NONE;
  attribute(c, GLX_CONFIG_CAVEAT, caveat);
  const int color =
      requested_sum(c, r, {GLX_RED_SIZE, GLX_GREEN_SIZE, GLX_BLUE_SIZE, GLX_ALPHA_SIZE});
  const int accum = requested_sum(
      c, r, {GLX_ACCUM_RED_SIZE, GLX_ACCUM_GREEN_SIZE, GLX_ACCUM_BLUE_SIZE, GLX_ACCUM_ALPHA_SIZE});
  int buffer_size = 0;
  attribute(c, GLX_BUFFER_SIZE, buffer_size);
  return std::tuple(caveat != GLX_NONE, -color, buffer_size, c.double_buffer, c.samples > 0,
                    c.samples, -c.depth_size, c.stencil_size, -accum, c.id);
}

}  // namespace

bool choose_configs(const std::vector<FBConfig>& all, const int* attribs,
                    std::vector<const FBConfig*>& out) {
  Request r;
  if (!parse_request(attribs, r)) return false;
  out.clear();
  for (const FBConfig& c : all)
    if (matches(c, r)) out.push_back(&c);
  std::stable_sort(out.begin(), out.end(), [&](const FBConfig* a, const FBConfig* b) {
    return sort_key(*a, r) < sort_key(*b, r);
  });
  return true;
}

namespace {

// The GLX 1.2 list: booleans stand alone, the rest take a value.
bool parse_visual_request(const int* attribs, Request& r, bool& rgba) {
  r = {{GLX_DOUBLEBUFFER, False}, {GLX_STEREO, False}, {GLX_LEVEL, 0}};
  rgba = false;
  for (const int* p = attribs; p && p[0] != None; ++p) {
    switch (p[0]) {
      case GLX_USE_GL: break;
      case GLX_RGBA: rgba = true; break;
      case GLX_DOUBLEBUFFER:
      case GLX_STEREO: r[p[0]] = True; break;
      case GLX_BUFFER_SIZE:
      case GLX_LEVEL:
      case GLX_AUX_BUFFERS:
      case GLX_RED_SIZE:
      case GLX_GREEN_SIZE:
      case GLX_BLUE_SIZE:
      case GLX_ALPHA_SIZE:
      case GLX_DEPTH_SIZE:
      case GLX_STENCIL_SIZE:
      case GLX_ACCUM_RED_SIZE:
      case GLX_ACCUM_GREEN_SIZE:
      case GLX_ACCUM_BLUE_SIZE:
      case GLX_ACCUM_ALPHA_SIZE:
      case GLX_SAMPLE_BUFFERS:
      case GLX_SAMPLES:
      case GLX_X_VISUAL_TYPE:
      case GLX_CONFIG_CAVEAT:
      case GLX_TRANSPARENT_TYPE:
        r[p[0]] = p[1];
        ++p;
        break;
      default: return false;
    }
  }
  return true;
}

bool satisfies(const FBConfig& c, const Request& r) {
  for (const auto& [attribute, want] : r) {
    int have = 0;
    glx::attribute(c, attribute, have);
    const bool exact = attribute == GLX_DOUBLEBUFFER || attribute == GLX_STEREO ||
                       attribute == GLX_LEVEL || attribute == GLX_X_VISUAL_TYPE ||
                       attribute == GLX_CONFIG_CAVEAT || attribute == GLX_TRANSPARENT_TYPE;
    if (exact ? have != want : have < want) return false;
  }
  return true;
}

// §3.4: an alpha, depth or accumulation request of zero prefers the smallest
// (none), otherwise the largest; stencil prefers the smallest that satisfies,
// and so do GLX_SAMPLE_BUFFERS and GLX_SAMPLES (GLX_ARB_multisample).
auto visual_key(const FBConfig& c, const Request& r) {
  const auto want = [&](int a) { return r.contains(a) ? r.at(a) : 0; };
  const int alpha = want(GLX_ALPHA_SIZE) == 0 ? c.alpha_size : -c.alpha_size;
  const int depth = want(GLX_DEPTH_SIZE) == 0 ? c.depth_size : -c.depth_size;
  const int accum = want(GLX_ACCUM_RED_SIZE) == 0 ? c.accum_size : -c.accum_size;
  return std::tuple(alpha, depth, c.stencil_size, accum, c.samples, c.id);
}

}  // namespace

const FBConfig* choose_visual_config(const std::vector<FBConfig>& all, const int* attribs) {
  Request r;
  bool rgba = false;
  if (!parse_visual_request(attribs, r, rgba) || !rgba) return nullptr;  // no colour index
  const FBConfig* best = nullptr;
  for (const FBConfig& c : all)
    if (satisfies(c, r) && (!best || visual_key(c, r) < visual_key(*best, r))) best = &c;
  return best;
}

}  // namespace utahgl::glx
