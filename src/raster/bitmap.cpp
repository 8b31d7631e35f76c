#include "raster/bitmap.h"

#include <algorithm>
#include <cmath>

#include "framebuffer/multisample.h"
#include "geometry/feedback.h"
#include "raster/attributes.h"
#include "raster/draw_state.h"

namespace utahgl::raster {
namespace {

constexpr int kBlock = fragment::kBlockSize;

// Window coordinates carry the float error of the transformation; a corner
// within this much below an integer is that integer (as in Mesa), so that
// glRasterPos2i under a pixel-exact glOrtho lands on its pixel.
constexpr double kCornerTolerance = 1e-4;

// Farther than this from the origin a bitmap covers no framebuffer pixel
// (sizes are below 2^31); keeps the arithmetic below in 64 bits.
constexpr double kMaxCorner = 1e15;

// §3.7: the lower-left corner is (floor(x_rp - x_bo), floor(y_rp - y_bo));
// false for NaN and positions no framebuffer reaches.
bool corner(float raster, float origin, int64_t* out) {
  const double c = std::floor(double{raster} - double{origin} + kCornerTolerance);
  if (!(std::fabs(c) < kMaxCorner)) return false;
  *out = static_cast<int64_t>(c);
  return true;
}

// Bits of the aligned block at (bx, by) whose pixels are 1 in the bitmap
// with its lower-left corner at (x0, y0); only pixels inside `box` are read.
uint64_t block_mask(const Bitmap& b, int64_t x0, int64_t y0, const PixelRect& box, int bx, int by) {
  uint64_t mask = 0;
  for (int y = std::max(by, box.y0); y < std::min(by + kBlock, box.y1); ++y) {
    for (int x = std::max(bx, box.x0); x < std::min(bx + kBlock, box.x1); ++x) {
      if (b.layout.at(b.image, x - x0, y - y0)) mask |= 1ull << ((y - by) * kBlock + (x - bx));
    }
  }
  return mask;
}

void draw(Context& ctx, const Bitmap& b) {
  int64_t x0, y0;
  if (!corner(ctx.raster_position.position.x, b.xorig, &x0) ||
      !corner(ctx.raster_position.position.y, b.yorig, &y0))
    return;
  const DrawState& ds = prepare(ctx);
  if (ds.shade == nullptr) return;
  // §4.1.1-§4.1.2: bitmap fragments are not bounded by the viewport, only by
  // the window and the scissor box.
  const Framebuffer& fb = *ctx.draw_framebuffer;
  const PixelRect box =
      intersect({static_cast<int>(std::clamp<int64_t>(x0, 0, fb.width)),
                 static_cast<int>(std::clamp<int64_t>(y0, 0, fb.height)),
                 static_cast<int>(std::clamp<int64_t>(x0 + b.width, 0, fb.width)),
                 static_cast<int>(std::clamp<int64_t>(y0 + b.height, 0, fb.height))},
                ds.window_bounds);
  if (box.empty()) return;
  // §3.7: every fragment has the raster position's z and colours.
  Vertex v;
  v.z = ctx.raster_position.position.z;
  v.color = ctx.raster_position.color;
  v.secondary_color = ctx.raster_position.secondary_color;
  v.texture_coords = ctx.raster_position.texture_coords;
  v.fog = ctx.raster_position.distance;  // §2.13, §3.10: the raster position's fog coordinate
  const fragment::Attributes attributes = point_attributes(v, ds.texture_units);
  for (int by = box.y0 & ~(kBlock - 1); by < box.y1; by += kBlock) {
    for (int bx = box.x0 & ~(kBlock - 1); bx < box.x1; bx += kBlock) {
      const uint64_t mask = block_mask(b, x0, y0, box, bx, by);
      if (mask != 0) ds.shade(ds.target, attributes, bx, by, mask);
    }
  }
}

}  // namespace

void bitmap(Context& ctx, const Bitmap& b) {
  RasterPositionState& r = ctx.raster_position;
  if (!r.valid) return;  // §3.7: ignored, and the raster position does not move
  // §5.2-5.3: in SELECT and FEEDBACK mode nothing is drawn, but the position moves.
  if (!geometry::divert_raster_command(ctx, GL_BITMAP_TOKEN) && b.image != nullptr && b.width > 0 &&
      b.height > 0 && !for_each_sample(ctx, coverage_mask(ctx), [&] { draw(ctx, b); }))
    draw(ctx, b);
  r.position.x += b.xmove;
  r.position.y += b.ymove;
}

}  // namespace utahgl::raster
