#include "framebuffer/clear.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "framebuffer/accum.h"
#include "framebuffer/draw_buffer.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "framebuffer/pixel_format.h"
#include "framebuffer/scissor_rect.h"
#include "state/context.h"

namespace utahgl {
namespace {

// One row of pixels of kBytes each takes value where mask lets it.
template <int kBytes>
void fill_row(uint8_t* p, int width, uint32_t value, uint32_t mask) {
  constexpr uint32_t kAll = kBytes == 4 ? 0xffffffffu : 0xffffffu;
  for (int x = 0; x < width; ++x, p += kBytes) {
    uint32_t word = value;
    if (mask != kAll) word = (value & mask) | (load_pixel(p, kBytes) & ~mask);
    std::memcpy(p, &word, kBytes);
  }
}

size_t pixels(const Framebuffer& fb) {
  return static_cast<size_t>(fb.width) * static_cast<size_t>(fb.height);
}

// §4.2.3: every pixel takes the clear colour where the writemask lets it.
void clear_color(const Context& ctx, const ColorBuffer& cb, const ScissorRect& r) {
  const uint32_t mask = channel_byte_mask(cb.format, color_write_channels(ctx));
  if (cb.origin == nullptr || mask == 0) return;
  const glm::vec4& c = ctx.color_buffer.color_clear_value;
  const FormatLayout l = layout(cb.format);
  uint32_t value = 0;
  for (int k = 0; k < 4; ++k) {
    if (l.offset[k] >= 0) value |= float_to_unorm8(c[k]) << (8 * l.offset[k]);
  }
  const uint32_t all = l.bytes == 4 ? 0xffffffffu : 0xffffffu;
  const int width = r.x1 - r.x0;
  const size_t row_bytes = static_cast<size_t>(width) * l.bytes;
  for (int y = r.y0; y < r.y1; ++y) {
    uint8_t* row = pixel_address(cb, r.x0, y);
    if (y > r.y0 && mask == all) {
      std::memcpy(row, pixel_address(cb, r.x0, r.y0), row_bytes);  // every row is the same
    } else if (l.bytes == 4) {
      fill_row<4>(row, width, value, mask);
    } else {
      fill_row<3>(row, width, value, mask);
    }
  }
}

// §2.11.1, §4.2.3: the clear depth in the buffer's fixed point, rounded to
// nearest as Mesa's util_pack_z does.
void clear_depth(const Context& ctx, Framebuffer& fb, const ScissorRect& r) {
  if (!fb.has_depth() || !ctx.depth.depth_writemask || fb.depth.data.size() < pixels(fb)) return;
  const double z = std::clamp(ctx.depth.depth_clear_value, 0.0, 1.0);
  const uint32_t value = static_cast<uint32_t>(std::llrint(z * fb.depth.max_value()));
  for (int y = r.y0; y < r.y1; ++y) {
    uint32_t* row = fb.depth.data.data() + static_cast<size_t>(y) * fb.width;
    std::fill(row + r.x0, row + r.x1, value);
  }
}

// §4.2.3: the clear index masked to the buffer's bits, written through the
// stencil writemask (§4.2.2).
void clear_stencil(const Context& ctx, Framebuffer& fb, const ScissorRect& r) {
  const uint32_t bits = fb.stencil.max_value();
  const uint32_t mask = ctx.stencil.stencil_writemask & bits;
  if (!fb.has_stencil() || mask == 0 || fb.stencil.data.size() < pixels(fb)) return;
  const auto value =
      static_cast<uint8_t>(static_cast<uint32_t>(ctx.stencil.stencil_clear_value) & mask);
  for (int y = r.y0; y < r.y1; ++y) {
    uint8_t* row = fb.stencil.data.data() + static_cast<size_t>(y) * fb.width;
    if (mask == bits) {
      std::fill(row + r.x0, row + r.x1, value);
      continue;
    }
    for (uint8_t* s = row + r.x0; s < row + r.x1; ++s) {
      *s = static_cast<uint8_t>((*s & ~mask) | value);
    }
  }
}

}  // namespace

void clear(Context& ctx, GLbitfield mask) {
  Framebuffer* fb = ctx.draw_framebuffer;
  if (fb == nullptr) return;
  // §4.2.3: a multisample buffer clears every sample; the accumulation buffer is the framebuffer's.
  constexpr GLbitfield kSampleBuffers =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
  if (for_each_sample(ctx, ~0u, [&] { clear(ctx, mask & kSampleBuffers); })) {
    mask &= ~kSampleBuffers;
    if (mask == 0) return;
  }
  const ScissorRect r = scissor_rect(ctx, *fb);
  if (r.empty()) return;
  if (mask & GL_COLOR_BUFFER_BIT) {
    const DrawColors colors = draw_colors(ctx, *fb);  // §4.2.3: every buffer drawn
    clear_color(ctx, *colors.first, r);
    if (colors.second) clear_color(ctx, *colors.second, r);
  }
  if (mask & GL_DEPTH_BUFFER_BIT) clear_depth(ctx, *fb, r);
  if (mask & GL_STENCIL_BUFFER_BIT) clear_stencil(ctx, *fb, r);
  if (mask & GL_ACCUM_BUFFER_BIT) clear_accum(ctx, *fb, r);
}

}  // namespace utahgl
