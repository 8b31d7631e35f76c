#include "framebuffer/texture_store.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "framebuffer/draw_buffer.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "framebuffer/pixel_format.h"
#include "framebuffer/pixel_store.h"
#include "framebuffer/pixel_transfer.h"
#include "framebuffer/read_pixels.h"
#include "state/texture_image_ops.h"

namespace utahgl {
namespace {

// Rows unpacked (or read from the framebuffer) at a time, so that an image
// never exists whole as float groups.
constexpr int kBandRows = 64;

// §3.8.13, table 3.21's expansion (state/texture.h): the RGBA8 texel of a
// transferred colour, its components taken as table 3.15 says (L and I from R).
uint32_t color_texel(GLenum base, const glm::vec4& c) {
  uint32_t r = float_to_unorm8(c.r), g = float_to_unorm8(c.g), b = float_to_unorm8(c.b),
           a = float_to_unorm8(c.a);
  switch (base) {
    case GL_ALPHA: r = g = b = 0; break;
    case GL_LUMINANCE: g = b = r, a = 255; break;
    case GL_LUMINANCE_ALPHA: g = b = r; break;
    case GL_INTENSITY: g = b = a = r; break;
    case GL_RGB: a = 255; break;
    default: break;
  }
  return r | g << 8 | b << 16 | a << 24;
}

// Writes transferred groups with their group (0, 0) at texel (x, y, z); the
// groups lie inside the image (the callers' region checks).
void store_groups(TextureImage& im, int dims, const PixelGroups& g, int x, int y, int z) {
  const TexelGrid grid = texel_grid(im, dims);
  for (int r = 0; r < g.height; ++r) {
    uint32_t* out = im.texels.data() + grid.index(x, y + r, z);
    const size_t first = static_cast<size_t>(r) * g.width;
    if (g.kind == GroupKind::kDepth) {
      for (int c = 0; c < g.width; ++c) {
        out[c] = std::bit_cast<uint32_t>(static_cast<float>(g.value[first + c]));
      }
    } else {
      for (int c = 0; c < g.width; ++c) out[c] = color_texel(im.base_format, g.color[first + c]);
    }
  }
}

// The common image exactly, fast: RGBA / UNSIGNED_BYTE groups from client
// memory into an RGBA image with no colour transfer. Each texel is then its
// group's four bytes (R in the lowest, state/texture.h), so rows are copied
// whole; what unpacking, the identity transfer and color_texel would make of
// them is the same. False, storing nothing, for any other image.
bool store_rgba8_rows(const PixelState& pixel, TextureImage& im, int dims, const ImageSource& src,
                      int x, int y, int z) {
  if constexpr (std::endian::native != std::endian::little) return false;
  if (src.captured || src.format != GL_RGBA || src.type != GL_UNSIGNED_BYTE ||
      im.base_format != GL_RGBA || !color_transfer_is_identity(pixel))
    return false;
  const ImageLayout layout = image_layout(src.store, src.width, src.format, src.type);
  const TexelGrid grid = texel_grid(im, dims);
  const auto* bytes = static_cast<const uint8_t*>(src.data);
  for (int k = 0; k < src.depth; ++k) {
    const uint8_t* image = bytes;
    if (src.three_d)
      image += (static_cast<ptrdiff_t>(src.store.skip_images) + k) * src.image_stride();
    for (int j = 0; j < src.height; ++j) {
      std::memcpy(im.texels.data() + grid.index(x, y + j, z + k), image + layout.offset(0, j),
                  static_cast<size_t>(src.width) * 4);
    }
  }
  return true;
}

// Rows [r0, r1) of what a display list captured.
PixelGroups captured_rows(const PixelGroups& captured, int width, int r0, int r1) {
  PixelGroups out;
  out.kind = captured.kind;
  out.width = width;
  out.height = r1 - r0;
  const size_t from = static_cast<size_t>(r0) * width, to = static_cast<size_t>(r1) * width;
  if (out.kind == GroupKind::kColor) {
    out.color.assign(captured.color.begin() + from, captured.color.begin() + to);
  } else {
    out.value.assign(captured.value.begin() + from, captured.value.begin() + to);
  }
  return out;
}

}  // namespace

PixelGroups ImageSource::rows(int r0, int r1) const {
  if (captured) return captured_rows(*captured, width, r0, r1);
  const int k = r0 / height, j0 = r0 % height;
  const auto* bytes = static_cast<const uint8_t*>(data);
  if (three_d) bytes += (static_cast<ptrdiff_t>(store.skip_images) + k) * image_stride();
  return unpack_pixels(store, width, format, type, bytes, 0, j0, width, j0 + (r1 - r0));
}

ptrdiff_t ImageSource::image_stride() const {
  const ptrdiff_t row = type == GL_BITMAP ? bitmap_layout(store, width).row_stride
                                          : image_layout(store, width, format, type).row_stride;
  return row * (store.image_height > 0 ? store.image_height : height);
}

bool ImageSource::addressable() const {
  constexpr double kLimit = 4.6e18;
  const double l = store.row_length > 0 ? store.row_length : width;
  const double group =
      type == GL_BITMAP ? 1.0
                        : double(is_packed(type) ? 1 : format_components(format)) * type_size(type);
  const double row = (l + 8.0) * group + 8.0;
  const double image_rows = store.image_height > 0 ? store.image_height : height;
  const double images = three_d ? double(store.skip_images) + depth : 1.0;
  return (images * (image_rows + store.skip_rows) + height) * row +
             (double(store.skip_pixels) + width) * group <
         kLimit;
}

ImageSource client_source(const PixelStoreState& store, const void* data, GLenum format,
                          GLenum type, GLsizei width, GLsizei height, GLsizei depth, int dims) {
  ImageSource s;
  s.data = data;
  s.store = store;
  s.format = format;
  s.type = type;
  s.width = width;
  s.height = height;
  s.depth = depth;
  s.three_d = dims == 3;
  if (!s.addressable()) s.data = nullptr;
  return s;
}

ImageSource captured_source(const PixelGroups* image, GLsizei width, GLsizei height,
                            GLsizei depth) {
  ImageSource s;
  s.captured = image;
  s.width = width;
  s.height = height;
  s.depth = depth;
  return s;
}

void fill(const PixelState& pixel, TextureImage& im, int dims, const ImageSource& src, int x, int y,
          int z) {
  if (src.empty() || src.width <= 0) return;
  if (store_rgba8_rows(pixel, im, dims, src, x, y, z)) return;
  const int total = src.total_rows();
  for (int r0 = 0; r0 < total;) {
    const int image_end = (r0 / src.height + 1) * src.height;
    const int r1 = std::min(r0 + kBandRows, image_end);
    PixelGroups g = src.rows(r0, r1);
    transfer(pixel, g);
    store_groups(im, dims, g, x, y + r0 % src.height, z + r0 / src.height);
    r0 = r1;
  }
}

bool FramebufferSource::readable() const {
  if (fb == nullptr) return false;
  const size_t pixels = static_cast<size_t>(fb->width) * static_cast<size_t>(fb->height);
  return kind == GroupKind::kColor ? color->origin != nullptr : fb->depth.data.size() >= pixels;
}

FramebufferSource framebuffer_source(const Context& ctx, GLenum base) {
  FramebufferSource s;
  resolve(ctx.read_framebuffer);
  s.fb = ctx.read_framebuffer;
  if (s.fb) s.color = &read_color_buffer(ctx, *s.fb);
  s.kind = base == GL_DEPTH_COMPONENT ? GroupKind::kDepth : GroupKind::kColor;
  return s;
}

void copy_pixels(const PixelState& pixel, const FramebufferSource& src, TextureImage& im, int dims,
                 GLint x, GLint y, GLsizei width, GLsizei height, int tx, int ty, int tz) {
  if (!src.readable() || width <= 0) return;
  for (int r0 = 0; r0 < height; r0 += kBandRows) {
    const int rows = std::min(kBandRows, height - r0);
    PixelGroups g = read_groups(*src.fb, *src.color, src.kind, x, y + r0, width, rows);
    if (g.width == 0 || g.height == 0) continue;
    transfer(pixel, g);
    store_groups(im, dims, g, tx + g.x0, ty + r0 + g.y0, tz);
  }
}

void pack_texture_image(const TextureImage& im, int dims, GLenum format, GLenum type,
                        const PixelStoreState& store, void* data) {
  const TexelGrid g = texel_grid(im, dims);
  const int width = static_cast<int>(g.row), height = static_cast<int>(g.rows);
  static const PixelState kNoTransfer{};  // §6.1.4: no pixel transfer
  ptrdiff_t image_stride = 0;
  if (dims == 3) {
    image_stride = image_layout(store, width, format, type).row_stride *
                   (store.image_height > 0 ? store.image_height : height);
  }
  const size_t per_image = g.row * g.rows;
  const bool depth_image = im.base_format == GL_DEPTH_COMPONENT;
  std::vector<uint32_t> rgba(depth_image ? 0 : per_image);
  std::vector<float> depth(depth_image ? per_image : 0);
  for (size_t k = 0; k < g.images; ++k) {
    auto* out = static_cast<uint8_t*>(data);
    if (dims == 3) out += (static_cast<ptrdiff_t>(store.skip_images) + k) * image_stride;
    const uint32_t* texels = im.texels.data() + k * per_image;
    if (depth_image) {
      for (size_t n = 0; n < per_image; ++n) depth[n] = std::bit_cast<float>(texels[n]);
      pack_depth_image(depth.data(), width, height, type, store, kNoTransfer, out);
    } else {
      for (size_t n = 0; n < per_image; ++n) {
        rgba[n] = packed_texel(im.base_format, format, texels[n]);
      }
      pack_rgba8_image(rgba.data(), width, height, format, type, store, kNoTransfer, out);
    }
  }
}

}  // namespace utahgl
