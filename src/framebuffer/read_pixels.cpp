// §4.3.2. The conversions reproduce Mesa's (the reference images): colour
// components rescale exactly from 8 bits, luminance goes through float, and
// depth follows Mesa's depth packing; with a pixel transfer that is not the
// identity (and for the packed types), components go through float.
#include "framebuffer/read_pixels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "framebuffer/draw_buffer.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "framebuffer/pixel_format.h"
#include "framebuffer/pixel_store.h"
#include "framebuffer/pixel_transfer.h"
#include "state/context.h"

namespace utahgl {
namespace {

// An 8-bit component v / 255 as type T, rescaled exactly; signed types take
// [(2^b - 1) c - 1] / 2 (table 4.7), which for these values is a shift.
template <typename T>
T from_unorm8(uint32_t v) {
  if constexpr (std::is_same_v<T, GLfloat>) {
    return static_cast<GLfloat>(v) * (1.0f / 255.0f);
  } else {
    constexpr uint32_t kReplicate = sizeof(T) == 1 ? 1u : sizeof(T) == 2 ? 0x101u : 0x1010101u;
    const uint32_t u = v * kReplicate;
    return static_cast<T>(std::is_signed_v<T> ? u >> 1 : u);
  }
}

// A float component c in [0, 1] as type T: scaled in float and rounded, as
// Mesa does, except that 1.0 saturates where Mesa's 32-bit types overflow.
template <typename T>
T from_float(float c) {
  if constexpr (std::is_same_v<T, GLfloat>) {
    return c;
  } else {
    constexpr double kMax = static_cast<double>(std::numeric_limits<T>::max());
    const double scaled = std::nearbyint(static_cast<double>(c * static_cast<float>(kMax)));
    return static_cast<T>(std::min(scaled, kMax));
  }
}

struct ColorSource {
  const ColorBuffer& buffer;
  FormatLayout layout;

  std::array<uint32_t, 4> rgba(int x, int y) const {
    const uint8_t* p = pixel_address(buffer, x, y);
    std::array<uint32_t, 4> c{};
    for (int k = 0; k < 4; ++k) c[k] = layout.offset[k] >= 0 ? p[layout.offset[k]] : 255u;
    return c;
  }

  glm::vec4 color(int x, int y) const {
    const std::array<uint32_t, 4> c = rgba(x, y);
    return glm::vec4(c[0], c[1], c[2], c[3]) * (1.0f / 255.0f);
  }
};

// The clipped rectangle and where its groups go.
struct Region {
  int x0, y0, x1, y1;  // framebuffer pixels, half-open
  int x, y;            // the requested origin
  uint8_t* data;
  ImageLayout layout;

  uint8_t* group(int px, int py) const { return data + layout.offset(px - x, py - y); }
};

// §4.3.2: pixel transfer as for DrawPixels, then the clamp; the components
// of format taken from the result (L = R + G + B, clamped).
template <typename T>
void pack_transferred_color(const ColorSource& src, const ComponentChannels& sel, const Region& r,
                            const PixelState& pixel) {
  const int size = r.layout.element_size;
  for (int py = r.y0; py < r.y1; ++py) {
    for (int px = r.x0; px < r.x1; ++px) {
      const glm::vec4 c = transfer_color(pixel, src.color(px, py));
      uint8_t* out = r.group(px, py);
      for (int k = 0; k < sel.count; ++k) {
        const int ch = sel.channel[k];
        const float v = ch == kLuminance ? std::min(c.r + c.g + c.b, 1.0f) : c[ch];
        store_element(out + k * size, from_float<T>(v), r.layout.swap_bytes);
      }
    }
  }
}

template <typename T>
void pack_color(const ColorSource& src, const ComponentChannels& sel, const Region& r,
                const PixelState& pixel) {
  if (!color_transfer_is_identity(pixel)) return pack_transferred_color<T>(src, sel, r, pixel);
  const int size = r.layout.element_size;
  for (int py = r.y0; py < r.y1; ++py) {
    for (int px = r.x0; px < r.x1; ++px) {
      const std::array<uint32_t, 4> c = src.rgba(px, py);
      uint8_t* out = r.group(px, py);
      for (int k = 0; k < sel.count; ++k) {
        T value;
        if (sel.luminance) {
          // Mesa sums and clamps in float, then converts.
          const float f = 1.0f / 255.0f;
          const float l = std::min(c[0] * f + c[1] * f + c[2] * f, 1.0f);
          value = from_float<T>(sel.channel[k] == kLuminance ? l : c[sel.channel[k]] * f);
        } else {
          value = from_unorm8<T>(c[sel.channel[k]]);
        }
        store_element(out + k * size, value, r.layout.swap_bytes);
      }
    }
  }
}

// Table 3.8 packing: each component of format, scaled to its field's bits
// and rounded, in its field of one element.
template <typename E>
void pack_packed(const ColorSource& src, GLenum format, const PackedType& packed, const Region& r,
                 const PixelState& pixel) {
  const ComponentChannels sel = format_channels(format);
  for (int py = r.y0; py < r.y1; ++py) {
    for (int px = r.x0; px < r.x1; ++px) {
      const glm::vec4 c = transfer_color(pixel, src.color(px, py));
      uint32_t e = 0;
      for (int k = 0; k < sel.count; ++k) {
        const auto field = static_cast<uint32_t>(std::lrint(c[sel.channel[k]] * packed.max(k)));
        e |= field << packed.shift[k];
      }
      store_element(r.group(px, py), static_cast<E>(e), r.layout.swap_bytes);
    }
  }
}

// A depth value of the given bits as type T, as Mesa packs it: unsigned int
// by bit replication, the rest through float d / (2^bits - 1).
// d replicated from its bits to 32 (unorm rescaling).
uint32_t replicate_to_32(uint32_t d, int bits) {
  uint32_t wide = 0;
  for (int shift = 32 - bits; shift > -bits; shift -= bits) {
    wide |= shift >= 0 ? d << shift : d >> -shift;
  }
  return wide;
}

template <typename T>
T from_depth(uint32_t d, int bits) {
  if constexpr (std::is_same_v<T, GLuint>) return replicate_to_32(d, bits);
  const float f = static_cast<float>(d / static_cast<double>((1ull << bits) - 1));
  if constexpr (std::is_same_v<T, GLfloat>) return f;
  if constexpr (std::is_same_v<T, GLushort>) return static_cast<T>(std::lrint(f * 65535.0f));
  if constexpr (std::is_same_v<T, GLubyte>) return static_cast<T>(static_cast<int>(f * 255.0f));
  if constexpr (std::is_same_v<T, GLbyte>) {
    return static_cast<T>((static_cast<int>(f * 255.0f) - 1) / 2);
  }
  if constexpr (std::is_same_v<T, GLshort>) {
    return static_cast<T>((static_cast<int>(f * 65535.0f) - 1) / 2);
  }
  return static_cast<T>(2147483647.0 * f);  // GLint
}

// §4.3.2: depth scale and bias apply (and the clamp) when they are not the identity.
template <typename T>
void pack_depth(const DepthBuffer& depth, int width, const Region& r, const PixelState& pixel) {
  const bool identity = pixel.transfer.depth_scale == 1.0f && pixel.transfer.depth_bias == 0.0f;
  const double max = depth.max_value();
  for (int py = r.y0; py < r.y1; ++py) {
    const uint32_t* row = depth.data.data() + static_cast<ptrdiff_t>(py) * width;
    for (int px = r.x0; px < r.x1; ++px) {
      const T value = identity ? from_depth<T>(row[px], depth.bits)
                               : from_float<T>(transfer_depth(pixel, row[px] / max));
      store_element(r.group(px, py), value, r.layout.swap_bytes);
    }
  }
}

// §4.3.2, table 4.6: an index as type T, masked to 2^n - 1 for unsigned and
// 2^(n-1) - 1 for signed integer types of n bits.
template <typename T>
T from_index(int64_t index) {
  if constexpr (std::is_same_v<T, GLfloat>) {
    return static_cast<GLfloat>(index);
  } else {
    return static_cast<T>(index & static_cast<int64_t>(std::numeric_limits<T>::max()));
  }
}

// Stencil indices after INDEX_SHIFT, INDEX_OFFSET and, with MAP_STENCIL, S_TO_S (§4.3.2).
template <typename T>
void pack_stencil(const StencilBuffer& stencil, int width, const Region& r,
                  const PixelState& pixel) {
  for (int py = r.y0; py < r.y1; ++py) {
    const uint8_t* row = stencil.data.data() + static_cast<ptrdiff_t>(py) * width;
    for (int px = r.x0; px < r.x1; ++px) {
      const int64_t index = transfer_stencil(pixel, row[px]);
      store_element(r.group(px, py), from_index<T>(index), r.layout.swap_bytes);
    }
  }
}

// Type BITMAP: the low bit of each index (table 4.6), packed as a bitmap.
void pack_stencil_bits(const StencilBuffer& stencil, int width, const Region& r,
                       const BitmapLayout& bits, const PixelState& pixel) {
  for (int py = r.y0; py < r.y1; ++py) {
    const uint8_t* row = stencil.data.data() + static_cast<ptrdiff_t>(py) * width;
    for (int px = r.x0; px < r.x1; ++px) {
      bits.put(r.data, px - r.x, py - r.y, (transfer_stencil(pixel, row[px]) & 1) != 0);
    }
  }
}

// Reading the buffer's own byte order as unsigned bytes is a copy per row.
bool copy_rows(const ColorBuffer& cb, GLenum format, GLenum type, const Region& r) {
  const bool same =
      type == GL_UNSIGNED_BYTE && ((format == GL_RGBA && cb.format == ColorFormat::kRGBA8) ||
                                   (format == GL_BGRA && cb.format == ColorFormat::kBGRA8) ||
                                   (format == GL_RGB && cb.format == ColorFormat::kRGB8) ||
                                   (format == GL_BGR && cb.format == ColorFormat::kBGR8));
  if (!same) return false;
  const size_t bytes = static_cast<size_t>(r.x1 - r.x0) * layout(cb.format).bytes;
  for (int py = r.y0; py < r.y1; ++py) {
    std::memcpy(r.group(r.x0, py), pixel_address(cb, r.x0, py), bytes);
  }
  return true;
}

template <typename T>
void pack(const Framebuffer& fb, const ColorBuffer& color, GLenum format, const Region& r,
          const PixelState& pixel) {
  if (format == GL_DEPTH_COMPONENT) {
    pack_depth<T>(fb.depth, fb.width, r, pixel);
  } else if (format == GL_STENCIL_INDEX) {
    pack_stencil<T>(fb.stencil, fb.width, r, pixel);
  } else {
    pack_color<T>(ColorSource{color, layout(color.format)}, format_channels(format), r, pixel);
  }
}

void pack_any_packed(const ColorBuffer& color, GLenum format, GLenum type, const Region& r,
                     const PixelState& pixel) {
  const ColorSource src{color, layout(color.format)};
  const PackedType packed = packed_type(type);
  switch (packed.bytes) {
    case 1: return pack_packed<uint8_t>(src, format, packed, r, pixel);
    case 2: return pack_packed<uint16_t>(src, format, packed, r, pixel);
    default: return pack_packed<uint32_t>(src, format, packed, r, pixel);
  }
}

template <typename T>
void pack_depth_values(const float* depth, const Region& r, const PixelState& pixel) {
  const bool identity = pixel.transfer.depth_scale == 1.0f && pixel.transfer.depth_bias == 0.0f;
  const int width = r.x1 - r.x0;
  for (int py = r.y0; py < r.y1; ++py) {
    for (int px = r.x0; px < r.x1; ++px) {
      const float d = depth[static_cast<size_t>(py) * width + px];
      store_element(r.group(px, py), from_float<T>(identity ? d : transfer_depth(pixel, d)),
                    r.layout.swap_bytes);
    }
  }
}

}  // namespace

void pack_rgba8_image(const uint32_t* rgba, int width, int height, GLenum format, GLenum type,
                      const PixelStoreState& store, const PixelState& pixel, void* data) {
  // The image as a colour buffer of RGBA8 pixels, read as ReadPixels reads one.
  ColorBuffer color;
  color.origin = reinterpret_cast<uint8_t*>(const_cast<uint32_t*>(rgba));
  color.row_stride = static_cast<ptrdiff_t>(width) * 4;
  color.format = ColorFormat::kRGBA8;
  const Region r{0,
                 0,
                 width,
                 height,
                 0,
                 0,
                 static_cast<uint8_t*>(data),
                 image_layout(store, width, format, type)};
  if (width <= 0 || height <= 0) return;
  if (color_transfer_is_identity(pixel) && !r.layout.swap_bytes &&
      copy_rows(color, format, type, r))
    return;
  if (is_packed(type)) return pack_any_packed(color, format, type, r, pixel);
  const ColorSource src{color, layout(color.format)};
  const ComponentChannels sel = format_channels(format);
  switch (type) {
    case GL_UNSIGNED_BYTE: return pack_color<GLubyte>(src, sel, r, pixel);
    case GL_BYTE: return pack_color<GLbyte>(src, sel, r, pixel);
    case GL_UNSIGNED_SHORT: return pack_color<GLushort>(src, sel, r, pixel);
    case GL_SHORT: return pack_color<GLshort>(src, sel, r, pixel);
    case GL_UNSIGNED_INT: return pack_color<GLuint>(src, sel, r, pixel);
    case GL_INT: return pack_color<GLint>(src, sel, r, pixel);
    default: return pack_color<GLfloat>(src, sel, r, pixel);
  }
}

void pack_depth_image(const float* depth, int width, int height, GLenum type,
                      const PixelStoreState& store, const PixelState& pixel, void* data) {
  if (width <= 0 || height <= 0) return;
  const Region r{0,
                 0,
                 width,
                 height,
                 0,
                 0,
                 static_cast<uint8_t*>(data),
                 image_layout(store, width, GL_DEPTH_COMPONENT, type)};
  switch (type) {
    case GL_UNSIGNED_BYTE: return pack_depth_values<GLubyte>(depth, r, pixel);
    case GL_BYTE: return pack_depth_values<GLbyte>(depth, r, pixel);
    case GL_UNSIGNED_SHORT: return pack_depth_values<GLushort>(depth, r, pixel);
    case GL_SHORT: return pack_depth_values<GLshort>(depth, r, pixel);
    case GL_UNSIGNED_INT: return pack_depth_values<GLuint>(depth, r, pixel);
    case GL_INT: return pack_depth_values<GLint>(depth, r, pixel);
    default: return pack_depth_values<GLfloat>(depth, r, pixel);
  }
}

void read_pixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                 GLenum type, void* data) {
  resolve(ctx.read_framebuffer);
  const Framebuffer* fb = ctx.read_framebuffer;
  if (fb == nullptr || data == nullptr) return;
  const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
  const size_t pixels = static_cast<size_t>(fb->width) * static_cast<size_t>(fb->height);
  const bool missing = depth     ? !fb->has_depth() || fb->depth.data.size() < pixels
                       : stencil ? !fb->has_stencil() || fb->stencil.data.size() < pixels
                                 : read_color_buffer(ctx, *fb).origin == nullptr;
  if (missing) return;
  // Groups outside the framebuffer are undefined (§4.3.2) and not written.
  const int64_t x1 = std::min<int64_t>(int64_t{x} + width, fb->width);
  const int64_t y1 = std::min<int64_t>(int64_t{y} + height, fb->height);
  const Region r{std::max(x, 0),
                 std::max(y, 0),
                 static_cast<int>(x1),
                 static_cast<int>(y1),
                 x,
                 y,
                 static_cast<uint8_t*>(data),
                 image_layout(ctx.pack, width, format, type)};
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  const PixelState& pixel = ctx.pixel;
  const bool plain = !depth && !stencil && color_transfer_is_identity(pixel);
  const ColorBuffer& color = read_color_buffer(ctx, *fb);  // §4.3.2: READ_BUFFER's
  if (plain && !r.layout.swap_bytes && copy_rows(color, format, type, r)) return;
  if (is_packed(type)) return pack_any_packed(color, format, type, r, pixel);
  switch (type) {
    case GL_BITMAP:
      return pack_stencil_bits(fb->stencil, fb->width, r, bitmap_layout(ctx.pack, width), pixel);
    case GL_UNSIGNED_BYTE: return pack<GLubyte>(*fb, color, format, r, pixel);
    case GL_BYTE: return pack<GLbyte>(*fb, color, format, r, pixel);
    case GL_UNSIGNED_SHORT: return pack<GLushort>(*fb, color, format, r, pixel);
    case GL_SHORT: return pack<GLshort>(*fb, color, format, r, pixel);
    case GL_UNSIGNED_INT: return pack<GLuint>(*fb, color, format, r, pixel);
    case GL_INT: return pack<GLint>(*fb, color, format, r, pixel);
    default: return pack<GLfloat>(*fb, color, format, r, pixel);
  }
}

PixelGroups read_groups(const Framebuffer& fb, const ColorBuffer& color, GroupKind kind, GLint x,
                        GLint y, GLsizei width, GLsizei height) {
  PixelGroups g;
  g.kind = kind;
  const int64_t x0 = std::max<int64_t>(x, 0), y0 = std::max<int64_t>(y, 0);
  const int64_t x1 = std::min<int64_t>(int64_t{x} + width, fb.width);
  const int64_t y1 = std::min<int64_t>(int64_t{y} + height, fb.height);
  if (x0 >= x1 || y0 >= y1) return g;
  g.x0 = static_cast<int>(x0 - x);
  g.y0 = static_cast<int>(y0 - y);
  g.width = static_cast<int>(x1 - x0);
  g.height = static_cast<int>(y1 - y0);
  g.allocate();
  const ColorSource src{color, layout(color.format)};
  const double depth_max = fb.depth.max_value();
  for (int j = 0; j < g.height; ++j) {
    const int py = static_cast<int>(y0) + j;
    for (int i = 0; i < g.width; ++i) {
      const int px = static_cast<int>(x0) + i;
      const size_t at = static_cast<size_t>(j) * g.width + i, pixel = size_t(py) * fb.width + px;
      if (kind == GroupKind::kColor) {
        g.color[at] = src.color(px, py);
      } else if (kind == GroupKind::kDepth) {
        g.value[at] = fb.depth.data[pixel] / depth_max;
      } else {
        g.value[at] = fb.stencil.data[pixel];
      }
    }
  }
  return g;
}

}  // namespace utahgl
