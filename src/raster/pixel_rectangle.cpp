#include "raster/pixel_rectangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "raster/attributes.h"
#include "raster/draw_state.h"

namespace utahgl::raster {
namespace {

constexpr int kBlock = fragment::kBlockSize;

// §3.6.4: group n of a row covers the window x in [x_rp + z n, x_rp + z (n + 1))
// (mirrored for z < 0); a pixel belongs to the group whose span holds its
// centre. Returns n for pixel x, as a double (it may lie far outside the image).
double group_at(double pixel, double raster, double zoom) {
  return std::floor((pixel + 0.5 - raster) / zoom);
}

// The groups in [first, first + count) that pixels [0, size) reach.
void visible_span(double raster, double zoom, int size, int first, int count, int* lo, int* hi) {
  *lo = *hi = first;
  if (size <= 0 || count <= 0 || zoom == 0.0 || !std::isfinite(zoom) || !std::isfinite(raster))
    return;
  double a = group_at(0.0, raster, zoom), b = group_at(size - 1.0, raster, zoom);
  if (a > b) std::swap(a, b);
  *lo = static_cast<int>(std::clamp(a, double(first), double(first) + count));
  *hi = static_cast<int>(std::clamp(b + 1.0, double(first), double(first) + count));
}

// For each pixel column (or row) in [0, size), the index into the groups'
// columns it shows, or -1; and the range of pixels that show any.
struct Axis {
  std::vector<int> index;
  int lo = 0, hi = 0;
};

Axis axis(double raster, double zoom, int size, int first, int count) {
  Axis a;
  a.index.assign(static_cast<size_t>(std::max(size, 0)), -1);
  int lo, hi;
  visible_span(raster, zoom, size, first, count, &lo, &hi);
  if (lo >= hi) return a;
  // The pixels of groups lo .. hi - 1, with one pixel of slack for rounding.
  const double e0 = raster + zoom * lo, e1 = raster + zoom * hi;
  const int p0 =
      static_cast<int>(std::clamp(std::floor(std::min(e0, e1)) - 1.0, 0.0, double(size)));
  const int p1 = static_cast<int>(std::clamp(std::ceil(std::max(e0, e1)) + 1.0, 0.0, double(size)));
  a.lo = p1;
  for (int p = p0; p < p1; ++p) {
    const double n = group_at(p, raster, zoom);
    if (n < first || n >= double(first) + count) continue;
    a.index[p] = static_cast<int>(n) - first;
    a.lo = std::min(a.lo, p);
    a.hi = p + 1;
  }
  return a;
}

// §4.3.1: a stencil index replaces the buffer's bits under the writemask; of
// the fragment operations only pixel ownership and the scissor test apply.
void write_stencil(Context& ctx, const PixelGroups& g, const Axis& xs, const Axis& ys,
                   const PixelRect& box) {
  Framebuffer& fb = *ctx.draw_framebuffer;
  const uint32_t max = fb.stencil.max_value(), mask = ctx.stencil.stencil_writemask & max;
  for (int y = std::max(ys.lo, box.y0); y < std::min(ys.hi, box.y1); ++y) {
    if (ys.index[y] < 0) continue;
    for (int x = std::max(xs.lo, box.x0); x < std::min(xs.hi, box.x1); ++x) {
      if (xs.index[x] < 0) continue;
      const double v = g.value[static_cast<size_t>(ys.index[y]) * g.width + xs.index[x]];
      const auto s = static_cast<uint32_t>(static_cast<int64_t>(v)) & max;
      uint8_t& d = fb.stencil.data[static_cast<size_t>(y) * fb.width + x];
      d = static_cast<uint8_t>((d & ~mask) | (s & mask));
    }
  }
}

// Per-pixel colours or depths of one 8x8 block, and which of its pixels show a group.
struct Block {
  std::array<std::array<float, 4>, fragment::kBlockPixels> color;
  std::array<float, fragment::kBlockPixels> depth;
  uint64_t mask = 0;
};

void fill_block(const PixelGroups& g, const Axis& xs, const Axis& ys, const PixelRect& box, int bx,
                int by, Block& b) {
  b.mask = 0;
  const bool depth = g.kind == GroupKind::kDepth;
  for (int y = std::max(by, box.y0); y < std::min(by + kBlock, box.y1); ++y) {
    if (ys.index[y] < 0) continue;
    const size_t row = static_cast<size_t>(ys.index[y]) * g.width;
    for (int x = std::max(bx, box.x0); x < std::min(bx + kBlock, box.x1); ++x) {
      if (xs.index[x] < 0) continue;
      const int bit = (y - by) * kBlock + (x - bx);
      if (depth) {
        b.depth[bit] = static_cast<float>(g.value[row + xs.index[x]]);
      } else {
        const glm::vec4& c = g.color[row + xs.index[x]];
        b.color[bit] = {c.r, c.g, c.b, c.a};
      }
      b.mask |= 1ull << bit;
    }
  }
}

// §3.6.4: the fragments take the groups' colours (or depths) per pixel, the
// rest from the raster position, and go through every fragment operation
// (the general path, as primitives do).
void shade_fragments(const DrawState& ds, const Context& ctx, const PixelGroups& g, const Axis& xs,
                     const Axis& ys, const PixelRect& box) {
  const RasterPositionState& rp = ctx.raster_position;
  Vertex v;
  v.z = rp.position.z;
  v.color = rp.color;
  v.secondary_color = rp.secondary_color;
  v.texture_coords = rp.texture_coords;
  fragment::Attributes attributes = point_attributes(v, ds.texture_units);
  Block b;
  if (g.kind == GroupKind::kDepth) {
    attributes.pixels.depth = b.depth.data();
  } else {
    attributes.pixels.color = b.color.data();
  }
  for (int by = box.y0 & ~(kBlock - 1); by < box.y1; by += kBlock) {
    for (int bx = box.x0 & ~(kBlock - 1); bx < box.x1; bx += kBlock) {
      fill_block(g, xs, ys, box, bx, by, b);
      if (b.mask != 0) ds.shade_general(ds.target, attributes, bx, by, b.mask);
    }
  }
}

}  // namespace

GroupRect visible_groups(const Context& ctx, GLsizei width, GLsizei height) {
  const Framebuffer* fb = ctx.draw_framebuffer;
  const RasterPositionState& rp = ctx.raster_position;
  if (fb == nullptr || !rp.valid) return {};
  const PixelTransferState& t = ctx.pixel.transfer;
  GroupRect r;
  visible_span(rp.position.x, t.zoom_x, fb->width, 0, width, &r.x0, &r.x1);
  visible_span(rp.position.y, t.zoom_y, fb->height, 0, height, &r.y0, &r.y1);
  return r;
}

void draw_pixels(Context& ctx, const PixelGroups& g) {
  // §3.6.4: each sample plane in turn (a plane is single-sample: no recursion).
  if (for_each_sample(ctx, coverage_mask(ctx), [&] { draw_pixels(ctx, g); })) return;
  Framebuffer* fb = ctx.draw_framebuffer;
  if (fb == nullptr || g.width <= 0 || g.height <= 0) return;
  const RasterPositionState& rp = ctx.raster_position;
  const PixelTransferState& t = ctx.pixel.transfer;
  const Axis xs = axis(rp.position.x, t.zoom_x, fb->width, g.x0, g.width);
  const Axis ys = axis(rp.position.y, t.zoom_y, fb->height, g.y0, g.height);
  if (xs.lo >= xs.hi || ys.lo >= ys.hi) return;
  const DrawState& ds = prepare(ctx);
  // §4.1.1: pixel rectangles are bounded by the window (and scissor), not the viewport.
  const PixelRect box = intersect(ds.window_bounds, {xs.lo, ys.lo, xs.hi, ys.hi});
  if (box.empty()) return;
  if (g.kind == GroupKind::kStencil) {
    const size_t pixels = static_cast<size_t>(fb->width) * static_cast<size_t>(fb->height);
    if (fb->has_stencil() && fb->stencil.data.size() >= pixels) write_stencil(ctx, g, xs, ys, box);
    return;
  }
  if (ds.shade_general != nullptr) shade_fragments(ds, ctx, g, xs, ys, box);
}

}  // namespace utahgl::raster
