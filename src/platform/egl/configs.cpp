#include "platform/egl/configs.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "state/limits.h"

namespace utahgl::egl {
namespace {

constexpr EGLint kDontCare = EGL_DONT_CARE;
using x11::kChannelBits;

}  // namespace

std::vector<Config> make_configs(const std::vector<x11::FBConfig>& all, bool windows) {
  std::vector<Config> out;
  for (const x11::FBConfig& f : all) {
    if (f.accum_size > 0) continue;
    Config c;
    c.fb = f;
    c.surface_type = EGL_PBUFFER_BIT;
    if (windows && f.double_buffer)
      c.surface_type |= EGL_WINDOW_BIT | EGL_SWAP_BEHAVIOR_PRESERVED_BIT;
    if (windows && !f.double_buffer) c.surface_type |= EGL_PIXMAP_BIT;
    out.push_back(c);
  }
  return out;
}

bool attribute(const Config& c, EGLint attribute, EGLint& value) {
  const x11::FBConfig& f = c.fb;
  const bool native = f.visual != nullptr;
  switch (attribute) {
    case EGL_BUFFER_SIZE: value = 3 * kChannelBits + f.alpha_size; return true;
    case EGL_RED_SIZE:
    case EGL_GREEN_SIZE:
    case EGL_BLUE_SIZE: value = kChannelBits; return true;
    case EGL_ALPHA_SIZE: value = f.alpha_size; return true;
    case EGL_LUMINANCE_SIZE:
    case EGL_ALPHA_MASK_SIZE:
    case EGL_LEVEL:
    case EGL_MIN_SWAP_INTERVAL:
    case EGL_TRANSPARENT_RED_VALUE:
    case EGL_TRANSPARENT_GREEN_VALUE:
    case EGL_TRANSPARENT_BLUE_VALUE: value = 0; return true;
    case EGL_SAMPLE_BUFFERS: value = f.samples > 0 ? 1 : 0; return true;
    case EGL_SAMPLES: value = f.samples; return true;
    case EGL_BIND_TO_TEXTURE_RGB:
    case EGL_BIND_TO_TEXTURE_RGBA: value = EGL_FALSE; return true;
    case EGL_COLOR_BUFFER_TYPE: value = EGL_RGB_BUFFER; return true;
    case EGL_CONFIG_CAVEAT: value = EGL_NONE; return true;
    case EGL_CONFIG_ID: value = f.id; return true;
    case EGL_CONFORMANT:
    case EGL_RENDERABLE_TYPE: value = EGL_OPENGL_BIT; return true;
    case EGL_DEPTH_SIZE: value = f.depth_size; return true;
    case EGL_STENCIL_SIZE: value = f.stencil_size; return true;
    case EGL_MAX_PBUFFER_WIDTH:
    case EGL_MAX_PBUFFER_HEIGHT: value = kMaxFramebufferDim; return true;
    case EGL_MAX_PBUFFER_PIXELS: value = kMaxFramebufferDim * kMaxFramebufferDim; return true;
    case EGL_MAX_SWAP_INTERVAL: value = kMaxSwapInterval; return true;
    case EGL_NATIVE_RENDERABLE: value = native ? EGL_TRUE : EGL_FALSE; return true;
    case EGL_NATIVE_VISUAL_ID: value = static_cast<EGLint>(f.visual_id); return true;
    case EGL_NATIVE_VISUAL_TYPE: value = native ? TrueColor : EGL_NONE; return true;
    case EGL_SURFACE_TYPE: value = c.surface_type; return true;
    case EGL_TRANSPARENT_TYPE: value = EGL_NONE; return true;
    default: return false;
  }
}

namespace {

enum class Match { kAtLeast, kExact, kMask, kIgnore, kSpecial };

struct Criterion {
  EGLint attribute;
  EGLint default_value;
  Match match;
};

// Table 3.4: defaults and how each attribute is matched.
constexpr Criterion kCriteria[] = {
    {EGL_BUFFER_SIZE, 0, Match::kAtLeast},
    {EGL_RED_SIZE, 0, Match::kAtLeast},
    {EGL_GREEN_SIZE, 0, Match::kAtLeast},
    {EGL_BLUE_SIZE, 0, Match::kAtLeast},
    {EGL_LUMINANCE_SIZE, 0, Match::kAtLeast},
    {EGL_ALPHA_SIZE, 0, Match::kAtLeast},
    {EGL_ALPHA_MASK_SIZE, 0, Match::kAtLeast},
    {EGL_BIND_TO_TEXTURE_RGB, kDontCare, Match::kExact},
    {EGL_BIND_TO_TEXTURE_RGBA, kDontCare, Match::kExact},
    {EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER, Match::kExact},
    {EGL_CONFIG_CAVEAT, kDontCare, Match::kExact},
    {EGL_CONFIG_ID, kDontCare, Match::kExact},
    {EGL_CONFORMANT, 0, Match::kMask},
    {EGL_DEPTH_SIZE, 0, Match::kAtLeast},
    {EGL_LEVEL, 0, Match::kExact},
    {EGL_MATCH_NATIVE_PIXMAP, EGL_NONE, Match::kSpecial},
    {EGL_MAX_SWAP_INTERVAL, kDontCare, Match::kExact},
    {EGL_MIN_SWAP_INTERVAL, kDontCare, Match::kExact},
    {EGL_NATIVE_RENDERABLE, kDontCare, Match::kExact},
    {EGL_NATIVE_VISUAL_TYPE, kDontCare, Match::kExact},
    {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, Match::kMask},
    {EGL_SAMPLE_BUFFERS, 0, Match::kAtLeast},
    {EGL_SAMPLES, 0, Match::kAtLeast},
    {EGL_STENCIL_SIZE, 0, Match::kAtLeast},
    {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, Match::kMask},
    {EGL_TRANSPARENT_TYPE, EGL_NONE, Match::kExact},
    {EGL_TRANSPARENT_RED_VALUE, kDontCare, Match::kExact},
    {EGL_TRANSPARENT_GREEN_VALUE, kDontCare, Match::kExact},
    {EGL_TRANSPARENT_BLUE_VALUE, kDontCare, Match::kExact},
    {EGL_MAX_PBUFFER_WIDTH, kDontCare, Match::kIgnore},
    {EGL_MAX_PBUFFER_HEIGHT, kDontCare, Match::kIgnore},
    {EGL_MAX_PBUFFER_PIXELS, kDontCare, Match::kIgnore},
    {EGL_NATIVE_VISUAL_ID, kDontCare, Match::kIgnore},
};

using Request = std::map<EGLint, EGLint>;

bool parse_request(const EGLint* attribs, bool strict, Request& r) {
  for (const Criterion& c : kCriteria) r[c.attribute] = c.default_value;
  for (const EGLint* p = attribs; p && p[0] != EGL_NONE; p += 2) {
    if (!r.contains(p[0])) return false;
    r[p[0]] = p[1];
  }
  // Mesa's configurations all render OpenGL ES too: programs that ask for an
  // ES bit and then bind OpenGL (xscreensaver's hacks) find one there. By
  // default only the OpenGL bit of these masks counts.
  if (!strict)
    for (EGLint a : {EGL_RENDERABLE_TYPE, EGL_CONFORMANT})
      if (r[a] != kDontCare) r[a] &= EGL_OPENGL_BIT;
  return true;
}

bool transparent_value(EGLint attribute) {
  return attribute == EGL_TRANSPARENT_RED_VALUE || attribute == EGL_TRANSPARENT_GREEN_VALUE ||
         attribute == EGL_TRANSPARENT_BLUE_VALUE;
}

bool matches(const Config& config, const Request& r) {
  const EGLint id = r.at(EGL_CONFIG_ID);
  if (id != kDontCare) return config.fb.id == id;  // §3.4.1: all else is ignored
  for (const Criterion& c : kCriteria) {
    const EGLint want = r.at(c.attribute);
    if (want == kDontCare || c.match == Match::kIgnore || c.match == Match::kSpecial) continue;
    // The transparent values count only for EGL_TRANSPARENT_RGB, which none is.
    if (transparent_value(c.attribute) && r.at(EGL_TRANSPARENT_TYPE) != EGL_TRANSPARENT_RGB)
      continue;
    EGLint have = 0;
    attribute(config, c.attribute, have);
    if (c.match == Match::kAtLeast && have < want) return false;
    if (c.match == Match::kExact && have != want) return false;
    if (c.match == Match::kMask && (have & want) != want) return false;
  }
  return true;
}

// Rule 3: the colour bits of the components asked for (neither 0 nor EGL_DONT_CARE).
EGLint requested_color_bits(const Config& c, const Request& r) {
  EGLint sum = 0;
  for (EGLint a : {EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE}) {
    const EGLint want = r.at(a);
    EGLint have = 0;
    if (want != kDontCare && want > 0 && attribute(c, a, have)) sum += have;
  }
  return sum;
}

// §3.4.1's sort, rule by rule: caveat (1: none first; all are EGL_NONE),
// colour buffer type (2: all RGB), more requested colour bits (3), smaller
// EGL_BUFFER_SIZE (4), fewer sample buffers (5) and samples (6), smaller
// depth (7), stencil (8) and alpha mask (9, all 0), the native visual type
// (10, implementation-defined: equal), then the smaller EGL_CONFIG_ID (11).
auto sort_key(const Config& c, const Request& r) {
  EGLint buffer_size = 0;
  attribute(c, EGL_BUFFER_SIZE, buffer_size);
  return std::tuple(-requested_color_bits(c, r), buffer_size, c.fb.samples > 0, c.fb.samples,
                    c.fb.depth_size, c.fb.stencil_size, c.fb.id);
}

}  // namespace

EGLint choose_configs(const std::vector<Config>& all, const EGLint* attribs, bool strict,
                      std::vector<const Config*>& out, EGLint& native_pixmap) {
  Request r;
  if (!parse_request(attribs, strict, r)) return EGL_BAD_ATTRIBUTE;
  native_pixmap = r.at(EGL_MATCH_NATIVE_PIXMAP) == EGL_NONE ? 0 : r.at(EGL_MATCH_NATIVE_PIXMAP);
  out.clear();
  for (const Config& c : all)
    if (matches(c, r)) out.push_back(&c);
  std::stable_sort(out.begin(), out.end(), [&](const Config* a, const Config* b) {
    return sort_key(*a, r) < sort_key(*b, r);
  });
  return EGL_SUCCESS;
}

}  // namespace utahgl::egl
