// §3.3 points of size 1.
#include <cmath>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "raster/draw_state.h"

namespace utahgl::raster {

void point(const DrawState& ds, const Vertex& a) {
  if (!(std::fabs(a.x) <= kMaxCoordinate && std::fabs(a.y) <= kMaxCoordinate)) return;
  // The pixel containing the point, found as llvmpipe's legacy points do in
  // its top-down frame: snap with halves away from zero, and a point on a
  // pixel boundary belongs to the pixel above it there (below it bottom-up).
  const int64_t x = round_half_away(a.x * kSubpixelOne) + ds.subpixel_shift_x;
  const float y_top_down = static_cast<float>(ds.framebuffer_height) - a.y;
  const int64_t y = round_half_away(y_top_down * kSubpixelOne) - ds.subpixel_shift_y - 1;
  const int64_t px = x >> kSubpixelBits;
  const int64_t py = ds.framebuffer_height - 1 - (y >> kSubpixelBits);
  const PixelRect& b = ds.bounds;
  if (px < b.x0 || px >= b.x1 || py < b.y0 || py >= b.y1) return;
  constexpr int kBlock = fragment::kBlockSize;
  const int ix = static_cast<int>(px), iy = static_cast<int>(py);
  const uint64_t mask = 1ull << ((iy % kBlock) * kBlock + ix % kBlock);
  ds.shade(ds.target, point_attributes(a), ix - ix % kBlock, iy - iy % kBlock, mask);
}

}  // namespace utahgl::raster
