#include "framebuffer/accum.h"

#include <algorithm>
#include <cmath>

#include "framebuffer/draw_buffer.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "framebuffer/pixel_format.h"
#include "framebuffer/scissor_rect.h"
#include "state/context.h"

namespace utahgl {
namespace {

constexpr float kAccumScale = 32767.0f;

// Values are kept in [-1, 1] (§4.2.4 leaves larger ones undefined).
int16_t to_accum(float v) {
  const float clamped = std::clamp(v, -1.0f, 1.0f);
  return static_cast<int16_t>(std::isnan(clamped) ? 0
                                                  : std::lrint(clamped * kAccumScale));  // NaN: 0
}

float from_accum(int16_t a) { return static_cast<float>(a) / kAccumScale; }

// The colour buffer's pixel (x, y) as floats; a buffer without alpha reads 1.
glm::vec4 read_color(const ColorBuffer& cb, int x, int y) {
  const FormatLayout l = layout(cb.format);
  const uint32_t word = load_pixel(pixel_address(cb, x, y), l.bytes);
  glm::vec4 c(1.0f);
  for (int k = 0; k < 4; ++k)
    if (l.offset[k] >= 0) c[k] = static_cast<float>((word >> (8 * l.offset[k])) & 0xffu) / 255.0f;
  return c;
}

void write_color(const ColorBuffer& cb, int x, int y, const glm::vec4& c, uint32_t mask) {
  const FormatLayout l = layout(cb.format);
  uint8_t* p = pixel_address(cb, x, y);
  uint32_t word = 0;
  for (int k = 0; k < 4; ++k)
    if (l.offset[k] >= 0) word |= float_to_unorm8(c[k]) << (8 * l.offset[k]);
  store_pixel(p, l.bytes, (word & mask) | (load_pixel(p, l.bytes) & ~mask));
}

// Calls f(the 4 accumulation values, x, y) for the pixels of r.
template <typename F>
void each_pixel(Framebuffer& fb, const ScissorRect& r, F f) {
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      int16_t* a = &fb.accum.data[(static_cast<size_t>(y) * fb.width + x) * 4];
      f(a, x, y);
    }
  }
}

}  // namespace

void clear_accum(const Context& ctx, Framebuffer& fb, const ScissorRect& r) {
  if (!fb.has_accum()) return;
  int16_t value[4];
  for (int k = 0; k < 4; ++k) value[k] = to_accum(ctx.accum.accum_clear_value[k]);
  each_pixel(fb, r, [&](int16_t* a, int, int) { std::copy(value, value + 4, a); });
}

void accumulate(Context& ctx, GLenum op, float value) {
  resolve(ctx.draw_framebuffer);
  resolve(ctx.read_framebuffer);
  Framebuffer& fb = *ctx.draw_framebuffer;
  const Framebuffer* read = ctx.read_framebuffer ? ctx.read_framebuffer : &fb;
  const ScissorRect r = scissor_rect(ctx, fb);
  switch (op) {
    case GL_ACCUM:
    case GL_LOAD: {
      const ColorBuffer& source = read_color_buffer(ctx, *read);
      if (source.origin == nullptr) return;
      const bool load = op == GL_LOAD;
      const ScissorRect src{r.x0, r.y0, std::min(r.x1, read->width), std::min(r.y1, read->height)};
      each_pixel(fb, src, [&](int16_t* a, int x, int y) {
        const glm::vec4 c = read_color(source, x, y);
        for (int k = 0; k < 4; ++k)
          a[k] = to_accum((load ? 0.0f : from_accum(a[k])) + value * c[k]);
      });
      return;
    }
    case GL_RETURN: {
      const uint32_t mask = channel_byte_mask(fb.color.format, color_write_channels(ctx));
      const DrawColors colors = draw_colors(ctx, fb);
      if (colors.first->origin == nullptr || mask == 0) return;
      // §4.2.4: clamped to [0, 1] and written through the colour writemask
      // into every buffer DRAW_BUFFER names.
      each_pixel(fb, r, [&](int16_t* a, int x, int y) {
        glm::vec4 c;
        for (int k = 0; k < 4; ++k) c[k] = value * from_accum(a[k]);
        write_color(*colors.first, x, y, c, mask);
        if (colors.second) write_color(*colors.second, x, y, c, mask);
      });
      broadcast_color(fb);  // §3.2.1: a multisample buffer's samples take the result
      return;
    }
    case GL_MULT:
      each_pixel(fb, r, [&](int16_t* a, int, int) {
        for (int k = 0; k < 4; ++k) a[k] = to_accum(value * from_accum(a[k]));
      });
      return;
    default:  // GL_ADD
      each_pixel(fb, r, [&](int16_t* a, int, int) {
        for (int k = 0; k < 4; ++k) a[k] = to_accum(value + from_accum(a[k]));
      });
  }
}

}  // namespace utahgl
