// §3.6.4 and §4.3: pixel storage modes, glDrawPixels, glReadPixels and glCopyPixels.
#include <cmath>
#include <memory>
#include <new>
#include <optional>

#include "api/entry.h"
#include "api/lists.h"
#include "framebuffer/draw_buffer.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "framebuffer/pixel_store.h"
#include "framebuffer/pixel_transfer.h"
#include "framebuffer/read_pixels.h"
#include "geometry/feedback.h"
#include "raster/pixel_rectangle.h"

namespace utahgl::api {
namespace {

bool known_format(GLenum f) {
  return is_color_format(f) || f == GL_DEPTH_COMPONENT || f == GL_STENCIL_INDEX ||
         f == GL_COLOR_INDEX;
}

// §3.6.4 and §4.3.2: the error of a format/type pair, or NO_ERROR. BITMAP
// goes only with the index formats (INVALID_ENUM otherwise); a packed type
// needs a colour format of as many components (INVALID_OPERATION).
GLenum format_type_error(GLenum format, GLenum type) {
  const bool index = format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX;
  const bool known_type = type == GL_BITMAP ? index : is_element_type(type);
  if (!known_format(format) || !known_type) return GL_INVALID_ENUM;
  return packed_format_matches(format, type) ? GL_NO_ERROR : GL_INVALID_OPERATION;
}

// An image whose parameters describe more than 2^62 bytes cannot lie in
// memory: its offsets would overflow, so it is neither read nor written.
bool addressable(const PixelStoreState& store, GLsizei width, GLsizei height, GLenum format,
                 GLenum type) {
  constexpr double kLimit = 4.6e18;
  if (type == GL_BITMAP) {
    const BitmapLayout b = bitmap_layout(store, width);
    return (double(store.skip_rows) + height) * double(b.row_stride) +
               (double(store.skip_pixels) + width) / 8.0 <
           kLimit;
  }
  const double l = store.row_length > 0 ? store.row_length : width;
  const double group = double(is_packed(type) ? 1 : format_components(format)) * type_size(type);
  const double row = (l + 8.0) * group;  // padding included
  return (double(store.skip_rows) + height) * row + (double(store.skip_pixels) + width) * group <
         kLimit;
}

// The buffers format reads or writes exist (§4.3.1, §4.3.2).
bool has_buffer(const Framebuffer* fb, GroupKind kind) {
  if (kind == GroupKind::kDepth) return fb && fb->has_depth();
  if (kind == GroupKind::kStencil) return fb && fb->has_stencil();
  return true;
}

// §3.6.4: errors in the order Mesa checks them; false when the call fails.
bool valid_draw(Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type) {
  if (reject(ctx, ctx.begin_end.inside, GL_INVALID_OPERATION)) return false;
  if (reject(ctx, width < 0 || height < 0, GL_INVALID_VALUE)) return false;
  const GLenum error = format_type_error(format, type);
  if (reject(ctx, error != GL_NO_ERROR, error)) return false;
  return !reject(ctx, !has_buffer(ctx.draw_framebuffer, group_kind(format)), GL_INVALID_OPERATION);
}

// Unpacks what `rect` covers, recording OUT_OF_MEMORY when there is no room.
std::optional<PixelGroups> unpack_or_fail(Context& ctx, GLsizei width, GLsizei height,
                                          GLenum format, GLenum type, const void* data,
                                          const raster::GroupRect& rect) {
  if (data == nullptr || !addressable(ctx.unpack, width, height, format, type)) return {};
  try {
    return unpack_pixels(ctx.unpack, width, format, type, data, rect.x0, rect.y0, rect.x1, rect.y1);
  } catch (const std::bad_alloc&) {
    record_error(ctx, GL_OUT_OF_MEMORY);
    return {};
  }
}

// §3.6.5 then §3.6.4's rasterization (§4.3.1: the raster position is valid).
void transfer_and_draw(Context& ctx, PixelGroups&& groups) {
  try {
    transfer(ctx.pixel, groups);
  } catch (const std::bad_alloc&) {
    record_error(ctx, GL_OUT_OF_MEMORY);
    return;
  }
  raster::draw_pixels(ctx, groups);
}

bool is_unpack(GLenum pname) {
  return (pname >= GL_UNPACK_SWAP_BYTES && pname <= GL_UNPACK_ALIGNMENT) ||
         pname == GL_UNPACK_SKIP_IMAGES || pname == GL_UNPACK_IMAGE_HEIGHT;
}

GLint* store_field(Context& ctx, GLenum pname, bool& is_bool) {
  PixelStoreState& p = is_unpack(pname) ? ctx.unpack : ctx.pack;
  is_bool = false;
  switch (pname) {
    case GL_PACK_ROW_LENGTH:
    case GL_UNPACK_ROW_LENGTH: return &p.row_length;
    case GL_PACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_ROWS: return &p.skip_rows;
    case GL_PACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_PIXELS: return &p.skip_pixels;
    case GL_PACK_ALIGNMENT:
    case GL_UNPACK_ALIGNMENT: return &p.alignment;
    case GL_PACK_IMAGE_HEIGHT:
    case GL_UNPACK_IMAGE_HEIGHT: return &p.image_height;
    case GL_PACK_SKIP_IMAGES:
    case GL_UNPACK_SKIP_IMAGES: return &p.skip_images;
    case GL_PACK_SWAP_BYTES:
    case GL_UNPACK_SWAP_BYTES:
    case GL_PACK_LSB_FIRST:
    case GL_UNPACK_LSB_FIRST: is_bool = true; return nullptr;
    default: return nullptr;
  }
}

void pixel_store(GLenum pname, GLint value) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  bool is_bool = false;
  GLint* field = store_field(*ctx, pname, is_bool);
  if (is_bool) {
    PixelStoreState& p = is_unpack(pname) ? ctx->unpack : ctx->pack;
    const bool swap = pname == GL_PACK_SWAP_BYTES || pname == GL_UNPACK_SWAP_BYTES;
    (swap ? p.swap_bytes : p.lsb_first) = value != 0;
    return;
  }
  if (reject(*ctx, !field, GL_INVALID_ENUM)) return;
  const bool alignment = pname == GL_PACK_ALIGNMENT || pname == GL_UNPACK_ALIGNMENT;
  const bool bad = alignment ? value != 1 && value != 2 && value != 4 && value != 8 : value < 0;
  if (reject(*ctx, bad, GL_INVALID_VALUE)) return;
  *field = value;
}

// §5.4: a compiled DrawPixels keeps its image unpacked with the unpack
// state in force now (before pixel transfer, which applies when it runs);
// null when the call will fail or reads nothing.
std::shared_ptr<const PixelGroups> capture_pixels(Context& ctx, GLsizei width, GLsizei height,
                                                  GLenum format, GLenum type, const void* data,
                                                  bool* out_of_memory) {
  *out_of_memory = false;
  if (width <= 0 || height <= 0 || format_type_error(format, type) != GL_NO_ERROR) return {};
  const GLenum before = ctx.error;
  auto groups = unpack_or_fail(ctx, width, height, format, type, data, {0, 0, width, height});
  *out_of_memory = ctx.error != before;
  if (!groups) return {};
  try {
    return std::make_shared<const PixelGroups>(std::move(*groups));
  } catch (const std::bad_alloc&) {
    record_error(ctx, GL_OUT_OF_MEMORY);
    *out_of_memory = true;
    return {};
  }
}

}  // namespace

void exec_draw_pixels(Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                      const std::shared_ptr<const PixelGroups>& image) {
  if (!valid_draw(ctx, width, height, format, type)) return;
  if (geometry::divert_raster_command(ctx, GL_DRAW_PIXEL_TOKEN)) return;  // §5.2-5.3
  if (!image || !ctx.raster_position.valid) return;
  try {
    transfer_and_draw(ctx, PixelGroups(*image));
  } catch (const std::bad_alloc&) {
    record_error(ctx, GL_OUT_OF_MEMORY);
  }
}

// §4.3.3: the source is read whole first (so source and destination may
// overlap), then goes through pixel transfer and rasterization as DrawPixels.
void exec_copy_pixels(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, width < 0 || height < 0, GL_INVALID_VALUE)) return;
  const bool known = type == GL_COLOR || type == GL_DEPTH || type == GL_STENCIL;
  if (reject(ctx, !known, GL_INVALID_ENUM)) return;
  const GroupKind kind = type == GL_COLOR   ? GroupKind::kColor
                         : type == GL_DEPTH ? GroupKind::kDepth
                                            : GroupKind::kStencil;
  const Framebuffer* read = ctx.read_framebuffer;
  const bool missing = !has_buffer(read, kind) || !has_buffer(ctx.draw_framebuffer, kind);
  if (reject(ctx, missing, GL_INVALID_OPERATION)) return;
  if (geometry::divert_raster_command(ctx, GL_COPY_PIXEL_TOKEN)) return;  // §5.2-5.3
  if (!ctx.raster_position.valid || read == nullptr || width == 0 || height == 0) return;
  resolve(ctx.read_framebuffer);  // §3.2.1: a multisample buffer's resolution
  const size_t pixels = static_cast<size_t>(read->width) * static_cast<size_t>(read->height);
  const ColorBuffer& color = read_color_buffer(ctx, *read);
  const bool readable = kind == GroupKind::kColor   ? color.origin != nullptr
                        : kind == GroupKind::kDepth ? read->depth.data.size() >= pixels
                                                    : read->stencil.data.size() >= pixels;
  if (!readable) return;
  try {
    transfer_and_draw(ctx, read_groups(*read, color, kind, x, y, width, height));
  } catch (const std::bad_alloc&) {
    record_error(ctx, GL_OUT_OF_MEMORY);
  }
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glPixelStorei(GLenum pname, GLint param) { pixel_store(pname, param); }

// §4.3.1: a float for an integer parameter is rounded, for a boolean compared with 0.
UTAHGL_EXPORT void APIENTRY glPixelStoref(GLenum pname, GLfloat param) {
  const bool boolean = pname == GL_PACK_SWAP_BYTES || pname == GL_UNPACK_SWAP_BYTES ||
                       pname == GL_PACK_LSB_FIRST || pname == GL_UNPACK_LSB_FIRST;
  if (boolean) return pixel_store(pname, param != 0.0f);
  const bool representable = param > -2147483648.0f && param < 2147483647.0f;
  pixel_store(pname, representable ? static_cast<GLint>(std::lround(param)) : -1);
}

// §4.3.2: validate, then pack what lies inside the framebuffer.
UTAHGL_EXPORT void APIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height,
                                         GLenum format, GLenum type, void* data) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, width < 0 || height < 0, GL_INVALID_VALUE)) return;
  const GLenum error = format_type_error(format, type);
  if (reject(*ctx, error != GL_NO_ERROR, error)) return;
  const Framebuffer* fb = ctx->read_framebuffer;
  // Reading a buffer that does not exist, or indices of an RGBA buffer.
  const bool no_depth = format == GL_DEPTH_COMPONENT && (!fb || !fb->has_depth());
  const bool no_stencil = format == GL_STENCIL_INDEX && (!fb || !fb->has_stencil());
  const bool no_index = format == GL_COLOR_INDEX;
  if (reject(*ctx, no_depth || no_stencil || no_index, GL_INVALID_OPERATION)) return;
  if (!fb || !data || width == 0 || height == 0) return;
  if (!addressable(ctx->pack, width, height, format, type)) return;
  read_pixels(*ctx, x, y, width, height, format, type, data);
}

// §4.3.1: validate; then unpack only the groups that can reach the window.
UTAHGL_EXPORT void APIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                         const void* pixels) {
  UTAHGL_CONTEXT(ctx);
  if (ctx->lists.compiling()) {
    bool out_of_memory = false;
    auto image = capture_pixels(*ctx, width, height, format, type, pixels, &out_of_memory);
    if (out_of_memory) return;
    if (compile<Op::draw_pixels>(*ctx, width, height, format, type, std::move(image))) return;
  }
  if (!valid_draw(*ctx, width, height, format, type)) return;
  // §5.2-5.3: in SELECT and FEEDBACK mode nothing is read or drawn.
  if (geometry::divert_raster_command(*ctx, GL_DRAW_PIXEL_TOKEN)) return;
  const raster::GroupRect rect = raster::visible_groups(*ctx, width, height);
  if (rect.empty()) return;
  if (auto groups = unpack_or_fail(*ctx, width, height, format, type, pixels, rect)) {
    transfer_and_draw(*ctx, std::move(*groups));
  }
}

UTAHGL_EXPORT void APIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height,
                                         GLenum type) {
  UTAHGL_LISTED(copy_pixels, x, y, width, height, type);
}
