// The OSMesa face: contexts that render into a buffer the caller owns, in
// place (Mesa's <GL/osmesa.h> API, so programs built for Mesa run unchanged).
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string_view>
#include <unordered_map>

#include "api/entry.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "platform/procs.h"
#include "state/context.h"

struct osmesa_context {
  utahgl::Context gl;
  utahgl::Framebuffer fb;
  GLenum format = OSMESA_RGBA;
  void* buffer = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  GLint row_length = 0;  // OSMESA_ROW_LENGTH in pixels; 0 means the width
  bool y_up = true;      // OSMESA_Y_UP: row 0 of the buffer is the bottom row
  int samples = 0;       // OSMESA_SAMPLES_UTAHGL: 0 or 4 (§3.2.1)
};

namespace utahgl::platform {
namespace {

bool color_format(GLenum format, ColorFormat& out) {
  switch (format) {
    case OSMESA_RGBA: out = ColorFormat::kRGBA8; return true;
    case OSMESA_BGRA: out = ColorFormat::kBGRA8; return true;
    case OSMESA_ARGB: out = ColorFormat::kARGB8; return true;
    case OSMESA_RGB: out = ColorFormat::kRGB8; return true;
    case OSMESA_BGR: out = ColorFormat::kBGR8; return true;
    default: return false;  // COLOR_INDEX and RGB_565 are not offered
  }
}

int bytes_per_pixel(GLenum format) { return format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4; }

// Depth requests round to the buffer sizes Mesa's OSMesa gives: 16 or 24 bits.
int depth_storage_bits(GLint requested) {
  if (requested <= 0) return 0;
  return requested <= 16 ? 16 : 24;
}

// Test hook for the conformance runner: "dx,dy" in 1/256 pixel.
void read_debug_shift(Context& gl) {
  const char* s = std::getenv("UTAHGL_DEBUG_SUBPIXEL_SHIFT");
  int dx = 0, dy = 0;
  if (s && std::sscanf(s, "%d,%d", &dx, &dy) == 2) {
    gl.debug_subpixel_shift_x = dx;
    gl.debug_subpixel_shift_y = dy;
  }
}

// Points the colour buffer at the caller's memory with the current layout.
void layout_color(osmesa_context& c) {
  const ptrdiff_t row_bytes = static_cast<ptrdiff_t>(c.row_length > 0 ? c.row_length : c.fb.width) *
                              bytes_per_pixel(c.format);
  auto* base = static_cast<uint8_t*>(c.buffer);
  c.fb.color.origin = c.y_up ? base : base + (c.fb.height - 1) * row_bytes;
  c.fb.color.row_stride = c.y_up ? row_bytes : -row_bytes;
}

// Depth, stencil and accumulation follow the colour buffer's size (a new size
// starts cleared to the far plane, index 0 and zero); all or nothing on
// OUT_OF_MEMORY.
bool resize_ancillary(osmesa_context& c, GLsizei width, GLsizei height) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  Framebuffer& fb = c.fb;
  const bool depth = fb.has_depth() && fb.depth.data.size() != n;
  const bool stencil = fb.has_stencil() && fb.stencil.data.size() != n;
  const bool accum = fb.has_accum() && fb.accum.data.size() != 4 * n;
  try {
    std::vector<uint32_t> d(depth ? n : 0, fb.depth.max_value());
    std::vector<uint8_t> st(stencil ? n : 0, 0);
    std::vector<int16_t> a(accum ? 4 * n : 0, 0);
    if (depth) fb.depth.data = std::move(d);
    if (stencil) fb.stencil.data = std::move(st);
    if (accum) fb.accum.data = std::move(a);
  } catch (const std::bad_alloc&) {
    return false;
  }
  return true;
}

// §3.2.1: a multisample context's sample planes start as the caller's buffer
// (made again for a new buffer or size); all or nothing on OUT_OF_MEMORY.
bool follow_samples(osmesa_context& c, bool buffer_changed) {
  if (c.samples == 0 || !buffer_changed) return true;
  try {
    allocate_samples(c.fb, c.samples);
  } catch (const std::bad_alloc&) {
    allocate_samples(c.fb, 0);
    return false;
  }
  return true;
}

// A share list shares display lists and buffer objects (§2.9, §5.4), as in Mesa.
osmesa_context* create(GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits,
                       OSMesaContext share) {
  ColorFormat cf;
  if (!color_format(format, cf)) return nullptr;
  auto* c = new (std::nothrow) osmesa_context;
  if (!c) return nullptr;
  c->format = format;
  c->fb.color.format = cf;
  c->fb.depth.bits = depth_storage_bits(depth_bits);
  c->fb.stencil.bits = stencil_storage_bits(stencil_bits);
  c->fb.accum.bits = accum_storage_bits(accum_bits);
  read_debug_shift(c->gl);
  if (share) share_objects(share->gl, c->gl);
  return c;
}

// OSMesaCreateContextAttribs: name/value pairs ending in 0.
struct Attribs {
  GLenum format = OSMESA_RGBA;
  GLint depth_bits = 0;
  GLint stencil_bits = 0;
  GLint accum_bits = 0;
  GLint profile = OSMESA_COMPAT_PROFILE;
  GLint major = 1, minor = 0;
  GLint samples = 0;
};

bool parse_attribs(const int* list, Attribs& a) {
  for (const int* p = list; p && p[0] != 0; p += 2) {
    switch (p[0]) {
      case OSMESA_FORMAT: a.format = static_cast<GLenum>(p[1]); break;
      case OSMESA_DEPTH_BITS: a.depth_bits = p[1]; break;
      case OSMESA_STENCIL_BITS: a.stencil_bits = p[1]; break;
      case OSMESA_ACCUM_BITS: a.accum_bits = p[1]; break;
      case OSMESA_PROFILE: a.profile = p[1]; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: a.major = p[1]; break;
      case OSMESA_CONTEXT_MINOR_VERSION: a.minor = p[1]; break;
      case OSMESA_SAMPLES_UTAHGL: a.samples = p[1]; break;
      default: return false;
    }
  }
  // Only a compatibility context of GL 1.x can be had; a multisample buffer has 4 samples.
  const bool samples = a.samples == 0 || a.samples == kMultisampleSamples;
  return a.profile == OSMESA_COMPAT_PROFILE && a.major == 1 && a.minor >= 0 && a.minor <= 5 &&
         samples;
}

// The OSMesa functions themselves; the GL ones come from gl_proc.
OSMESAproc osmesa_proc(std::string_view name) {
  static const std::unordered_map<std::string_view, OSMESAproc> table = {
#define UTAHGL_OSMESA(name) {#name, reinterpret_cast<OSMESAproc>(&name)},
      UTAHGL_OSMESA(OSMesaCreateContext) UTAHGL_OSMESA(OSMesaCreateContextExt)
          UTAHGL_OSMESA(OSMesaCreateContextAttribs) UTAHGL_OSMESA(OSMesaDestroyContext)
              UTAHGL_OSMESA(OSMesaMakeCurrent) UTAHGL_OSMESA(OSMesaGetCurrentContext)
                  UTAHGL_OSMESA(OSMesaPixelStore) UTAHGL_OSMESA(OSMesaGetIntegerv)
                      UTAHGL_OSMESA(OSMesaGetDepthBuffer) UTAHGL_OSMESA(OSMesaGetColorBuffer)
                          UTAHGL_OSMESA(OSMesaGetProcAddress) UTAHGL_OSMESA(OSMesaColorClamp)
#undef UTAHGL_OSMESA
  };
  const auto it = table.find(name);
  return it == table.end() ? reinterpret_cast<OSMESAproc>(gl_proc(name)) : it->second;
}

thread_local osmesa_context* t_current = nullptr;

}  // namespace
}  // namespace utahgl::platform

using namespace utahgl;
using namespace utahgl::platform;

UTAHGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext share) {
  return create(format, 16, 8, 0,
                share);  // Mesa's default: 16-bit depth, 8-bit stencil, no accumulation
}

UTAHGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                              GLint stencilBits, GLint accumBits,
                                                              OSMesaContext share) {
  return create(format, depthBits, stencilBits, accumBits, share);
}

UTAHGL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList,
                                                                  OSMesaContext share) {
  Attribs a;
  if (!parse_attribs(attribList, a)) return nullptr;
  osmesa_context* c = create(a.format, a.depth_bits, a.stencil_bits, a.accum_bits, share);
  if (c && a.samples > 0) {
    c->samples = a.samples;
    // §3.2.1: the caller's buffer shows the samples' resolution once drawing is flushed.
    c->gl.flush_front = [c] { resolve(&c->fb); };
  }
  return c;
}

UTAHGL_EXPORT void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  if (t_current == ctx) {
    t_current = nullptr;
    set_current_context(nullptr);
  }
  delete ctx;
}

UTAHGL_EXPORT GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type,
                                                     GLsizei width, GLsizei height) {
  if (!ctx && !buffer) {  // release the current context
    t_current = nullptr;
    set_current_context(nullptr);
    return GL_TRUE;
  }
  if (!ctx || !buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1 ||
      width > kMaxFramebufferDim || height > kMaxFramebufferDim)
    return GL_FALSE;
  if (!resize_ancillary(*ctx, width, height)) return GL_FALSE;
  const bool buffer_changed = ctx->buffer != buffer || ctx->fb.width != width ||
                              ctx->fb.height != height || ctx->fb.multisample == nullptr;
  ctx->buffer = buffer;
  ctx->type = type;
  ctx->fb.width = width;
  ctx->fb.height = height;
  layout_color(*ctx);
  if (!follow_samples(*ctx, buffer_changed)) return GL_FALSE;
  ctx->gl.draw_framebuffer = &ctx->fb;
  ctx->gl.read_framebuffer = &ctx->fb;
  ctx->gl.dirty = kDirtyAll;
  // §2.11.1: the viewport starts as the whole window when first made current.
  if (!ctx->gl.viewport_initialized) {
    ctx->gl.transform.viewport = {0, 0, width, height};
    ctx->gl.scissor.scissor_box = {0, 0, width, height};  // §4.1.2: likewise
    ctx->gl.viewport_initialized = true;
  }
  t_current = ctx;
  set_current_context(&ctx->gl);
  return GL_TRUE;
}

UTAHGL_EXPORT OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return t_current; }

UTAHGL_EXPORT void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  osmesa_context* c = t_current;
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return record_error(c->gl, GL_INVALID_VALUE);
      c->row_length = value;
      break;
    case OSMESA_Y_UP: c->y_up = value != 0; break;
    default: return record_error(c->gl, GL_INVALID_ENUM);
  }
  layout_color(*c);
  c->gl.dirty = kDirtyAll;
}

UTAHGL_EXPORT void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  const osmesa_context* c = t_current;
  if (!value) return;
  switch (pname) {
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: *value = kMaxFramebufferDim; return;
    default: break;
  }
  if (!c) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c->fb.width; break;
    case OSMESA_HEIGHT: *value = c->fb.height; break;
    case OSMESA_FORMAT: *value = static_cast<GLint>(c->format); break;
    case OSMESA_TYPE: *value = static_cast<GLint>(c->type); break;
    case OSMESA_ROW_LENGTH: *value = c->row_length; break;
    case OSMESA_Y_UP: *value = c->y_up ? 1 : 0; break;
    default: record_error(const_cast<osmesa_context*>(c)->gl, GL_INVALID_ENUM); break;
  }
}

UTAHGL_EXPORT GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width,
                                                        GLint* height, GLint* bytesPerValue,
                                                        void** buffer) {
  const bool ok = c && c->fb.has_depth() && !c->fb.depth.data.empty();
  if (width) *width = ok ? c->fb.width : 0;
  if (height) *height = ok ? c->fb.height : 0;
  if (bytesPerValue) *bytesPerValue = ok ? static_cast<GLint>(sizeof(uint32_t)) : 0;
  if (buffer) *buffer = ok ? c->fb.depth.data.data() : nullptr;
  return ok ? GL_TRUE : GL_FALSE;
}

UTAHGL_EXPORT GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width,
                                                        GLint* height, GLint* format,
                                                        void** buffer) {
  const bool ok = c && c->buffer;
  if (width) *width = ok ? c->fb.width : 0;
  if (height) *height = ok ? c->fb.height : 0;
  if (format) *format = ok ? static_cast<GLint>(c->format) : 0;
  if (buffer) *buffer = ok ? c->buffer : nullptr;
  return ok ? GL_TRUE : GL_FALSE;
}

UTAHGL_EXPORT OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  return funcName ? osmesa_proc(funcName) : nullptr;
}

// Colours written to 8-bit buffers are always clamped (§2.14.6, §4.1.8);
// Mesa's flag only changes floating-point buffers, which we do not offer.
UTAHGL_EXPORT void GLAPIENTRY OSMesaColorClamp(GLboolean) {}
