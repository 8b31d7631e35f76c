// §6.1: state queries, enables, errors, strings, hints, Flush and Finish.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <mutex>
#include <string>

#include "api/get_conversion.h"
#include "api/lists.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/pixel_format.h"
#include "state/color_material.h"

// GL 2.1 named the query of the raster secondary colour (§2.13, table 6.5),
// which GL 1.5 keeps; Mesa answers it in every version, and so does utahgl.
#ifndef GL_CURRENT_RASTER_SECONDARY_COLOR
#define GL_CURRENT_RASTER_SECONDARY_COLOR 0x845F
#endif

#define UTAHGL_ALIAS(...)  // only UTAHGL_EXTENSIONS, the string, is wanted here
#include "api/generated/gl_aliases.inc"
#undef UTAHGL_ALIAS

namespace utahgl::api {
namespace {

enum Kind { kBool, kInt, kFloat, kNormalized };

// One queried value: up to 16 components, kept in double until converted.
struct Value {
  Kind kind = kInt;
  int count = 0;
  std::array<double, 16> v{};

  void add(double x) { v[count++] = x; }
  void add(bool x) { add(x ? 1.0 : 0.0); }
  void add(int x) { add(static_cast<double>(x)); }
  void add(GLenum x) { add(static_cast<double>(x)); }
  void add(float x) { add(static_cast<double>(x)); }
  template <int N, typename T, glm::qualifier Q>
  void add(const glm::vec<N, T, Q>& x) {
    for (int i = 0; i < N; ++i) add(x[i]);
  }
  void add(const glm::mat4& m) {
    for (int i = 0; i < 16; ++i) add(glm::value_ptr(m)[i]);
  }
  template <typename T, size_t N>
  void add(const std::array<T, N>& a) {
    for (const T& x : a) add(x);
  }
};

int depth_bits(const Context& c) { return c.draw_framebuffer ? c.draw_framebuffer->depth.bits : 0; }

int samples(const Context& c) { return c.draw_framebuffer ? c.draw_framebuffer->samples : 0; }

int accum_bits(const Context& c) { return c.draw_framebuffer ? c.draw_framebuffer->accum.bits : 0; }

int stencil_bits(const Context& c) {
  return c.draw_framebuffer ? c.draw_framebuffer->stencil.bits : 0;
}

// §4.1.5: the reference as the test uses it, clamped to [0, 2^s - 1] (as Mesa answers).
int stencil_ref(const Context& c) {
  const int max = (1 << stencil_bits(c)) - 1;
  return std::clamp(c.stencil.stencil_ref, 0, max);
}

int alpha_bits(const Context& c) {
  if (!c.draw_framebuffer) return 0;
  return layout(c.draw_framebuffer->color.format).offset[3] < 0 ? 0 : 8;
}

bool capability(const Context& c, GLenum cap, bool& on) {
  switch (cap) {
#define UTAHGL_CAP(name, field) \
  case name:                    \
    on = c.field;               \
    return true;
#include "state/capabilities.inc"
#undef UTAHGL_CAP
// glEnableClientState sets these (§2.8); glEnable only as a leniency.
#define UTAHGL_CLIENT_ARRAY(name, kind, pointer_name)   \
  case name:                                            \
    on = c.vertex_array[client_array(c, kind)].enabled; \
    return true;
#include "state/client_arrays.inc"
#undef UTAHGL_CLIENT_ARRAY
    default: return false;
  }
}

// Fills `out` for pname; false when the name is unknown.
bool lookup(const Context& c, GLenum pname, Value& out) {
  if (bool on; capability(c, pname, on)) {
    out.kind = kBool;
    out.add(on);
    return true;
  }
  switch (pname) {
#define UTAHGL_GET(name, k, expr) \
  case name:                      \
    out.kind = k;                 \
    out.add(expr);                \
    return true;
#include "state/get_table.inc"
#undef UTAHGL_GET
    default: return false;
  }
}

// §6.1.2: the conversions between the queried type and the stored one.
template <typename T>
T convert(const Value& val, double x) {
  if constexpr (std::is_same_v<T, GLboolean>)
    return x != 0.0 ? GL_TRUE : GL_FALSE;
  else if constexpr (std::is_same_v<T, GLint>)
    return val.kind == kNormalized ? normalized_to_int(x) : rounded_to_int(x);
  else
    return static_cast<T>(x);
}

template <typename T>
void get(GLenum pname, T* params) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  Value val;
  if (reject(*ctx, !lookup(*ctx, pname, val), GL_INVALID_ENUM)) return;
  if (!params) return;
  for (int i = 0; i < val.count; ++i) params[i] = convert<T>(val, val.v[i]);
}

bool set_capability(Context& ctx, GLenum cap, bool on) {
  switch (cap) {
#define UTAHGL_CAP(name, field) \
  case name:                    \
    ctx.field = on;             \
    return true;
#include "state/capabilities.inc"
#undef UTAHGL_CAP
// §2.8: client state, which glEnable sets only as Mesa's leniency does.
#define UTAHGL_CLIENT_ARRAY(name, kind, pointer_name)              \
  case name:                                                       \
    if (!lenient(ctx, Leniency::kEnableClientArray)) return false; \
    ctx.vertex_array[client_array(ctx, kind)].enabled = on;        \
    return true;
#include "state/client_arrays.inc"
#undef UTAHGL_CLIENT_ARRAY
    default: return false;
  }
}

GLenum* hint_target(Context& ctx, GLenum target) {
  HintState& h = ctx.hints;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: return &h.perspective_correction_hint;
    case GL_POINT_SMOOTH_HINT: return &h.point_smooth_hint;
    case GL_LINE_SMOOTH_HINT: return &h.line_smooth_hint;
    case GL_POLYGON_SMOOTH_HINT: return &h.polygon_smooth_hint;
    case GL_FOG_HINT: return &h.fog_hint;
    case GL_GENERATE_MIPMAP_HINT: return &h.generate_mipmap_hint;
    case GL_TEXTURE_COMPRESSION_HINT: return &h.texture_compression_hint;
    default: return nullptr;
  }
}

// §6.1.11: "<major>.<minor> <vendor information>". Every GL 1.5 command and all of its state
// are implemented: "1.5 utahgl <project version>". UTAHGL_GL_VERSION_OVERRIDE=1.N (N = 0...5,
// as Mesa's MESA_GL_VERSION_OVERRIDE) claims a lower version, for programs and tests that take
// another path below 1.5; a higher or malformed value is ignored, with one line on stderr.
const char* version_string() {
  static const std::array<std::string, 6> versions = [] {
    std::array<std::string, 6> v;
    for (int n = 0; n < 6; ++n) v[n] = "1." + std::to_string(n) + " utahgl " UTAHGL_PROJECT_VERSION;
    return v;
  }();
  const char* o = std::getenv("UTAHGL_GL_VERSION_OVERRIDE");
  if (!o) return versions[5].c_str();
  if (o[0] == '1' && o[1] == '.' && o[2] >= '0' && o[2] <= '5' && !o[3])
    return versions[o[2] - '0'].c_str();
  static std::once_flag warned;
  std::call_once(warned, [o] {
    std::fprintf(stderr, "utahgl: UTAHGL_GL_VERSION_OVERRIDE=%s ignored: only 1.0 to 1.5\n", o);
  });
  return versions[5].c_str();
}

}  // namespace

void exec_enable(Context& ctx, GLenum cap, bool on) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !set_capability(ctx, cap, on), GL_INVALID_ENUM)) return;
  // §2.14.3: enabling colour material takes the current colour at once.
  if (cap == GL_COLOR_MATERIAL && on) apply_color_material(ctx.lighting, ctx.current.color);
}

void exec_hint(Context& ctx, GLenum target, GLenum mode) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  GLenum* h = hint_target(ctx, target);
  const bool known_mode = mode == GL_FASTEST || mode == GL_NICEST || mode == GL_DONT_CARE;
  if (reject(ctx, !h || !known_mode, GL_INVALID_ENUM)) return;
  *h = mode;
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glEnable(GLenum cap) { UTAHGL_LISTED(enable, cap, true); }
UTAHGL_EXPORT void APIENTRY glDisable(GLenum cap) { UTAHGL_LISTED(enable, cap, false); }

UTAHGL_EXPORT GLboolean APIENTRY glIsEnabled(GLenum cap) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx, GL_FALSE);
  bool on = false;
  if (reject(*ctx, !capability(*ctx, cap, on), GL_INVALID_ENUM)) return GL_FALSE;
  return on ? GL_TRUE : GL_FALSE;
}

UTAHGL_EXPORT void APIENTRY glGetBooleanv(GLenum p, GLboolean* v) { get(p, v); }
UTAHGL_EXPORT void APIENTRY glGetIntegerv(GLenum p, GLint* v) { get(p, v); }
UTAHGL_EXPORT void APIENTRY glGetFloatv(GLenum p, GLfloat* v) { get(p, v); }
UTAHGL_EXPORT void APIENTRY glGetDoublev(GLenum p, GLdouble* v) { get(p, v); }

UTAHGL_EXPORT GLenum APIENTRY glGetError(void) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx, 0);
  const GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

UTAHGL_EXPORT const GLubyte* APIENTRY glGetString(GLenum name) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx, nullptr);
  const char* s = nullptr;
  switch (name) {
    case GL_VENDOR: s = "utahgl"; break;
    case GL_RENDERER: s = "utahgl (CPU, fixed function)"; break;
    // §6.1.11: "<major>.<minor> <vendor information>": what is really there.
    case GL_VERSION: s = version_string(); break;
    case GL_EXTENSIONS: s = UTAHGL_EXTENSIONS; break;
    default: record_error(*ctx, GL_INVALID_ENUM); return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

UTAHGL_EXPORT void APIENTRY glHint(GLenum target, GLenum mode) {
  UTAHGL_LISTED(hint, target, mode);
}

// Rendering is complete when each command returns: what is left is showing a
// single-buffered drawable (§5.5).
UTAHGL_EXPORT void APIENTRY glFlush(void) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (ctx->flush_front) ctx->flush_front();
}
UTAHGL_EXPORT void APIENTRY glFinish(void) { glFlush(); }
