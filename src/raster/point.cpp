// §3.3 aliased points: squares of the rounded size.
#include <algorithm>
#include <array>
#include <cmath>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "raster/draw_state.h"
#include "raster/multisample.h"
#include "raster/smooth.h"

namespace utahgl::raster {
namespace {

// §3.3: the size rounded to an integer, at least 1. llvmpipe's legacy points
// round in 1/256 pixel with halves down (1.5 draws 1 pixel wide).
int64_t rounded_width(float size) {
  const int64_t fixed = round_half_away(std::min(size, kMaxCoordinate) * kSubpixelOne);
  return std::max<int64_t>(1, (fixed + kHalfPixel - 1) >> kSubpixelBits);
}

// The first pixel of the square along one axis, p in 1/256 pixel: an odd
// width centres it on the pixel containing p, an even one on the pixel corner
// nearest p (§3.3).
int64_t first_pixel(int64_t p, int64_t width) {
  if (width % 2 == 1) return (p >> kSubpixelBits) - (width - 1) / 2;
  return ((p + kHalfPixel) >> kSubpixelBits) - width / 2;
}

}  // namespace

void point(const DrawState& ds, const Vertex& a) {
  if (ds.multisample) return multisample_point(ds, a);
  if (ds.point_smooth) {
    smooth_point(ds, a);
    return;
  }
  if (!(std::fabs(a.x) <= kMaxCoordinate && std::fabs(a.y) <= kMaxCoordinate)) return;
  if (!(a.point_size > 0.0f)) return;
  // Found as llvmpipe's legacy points do in its top-down frame: snap with
  // halves away from zero, and a point on a pixel boundary belongs to the
  // pixel above it there (below it bottom-up).
  const int64_t x = round_half_away(a.x * kSubpixelOne) + ds.subpixel_shift_x;
  const float y_top_down = static_cast<float>(ds.framebuffer_height) - a.y;
  const int64_t y = round_half_away(y_top_down * kSubpixelOne) - ds.subpixel_shift_y - 1;
  const int64_t w = rounded_width(a.point_size);
  const int64_t x0 = first_pixel(x, w);
  const int64_t y1 = ds.framebuffer_height - first_pixel(y, w);  // one past the top row
  const PixelRect& b = ds.bounds;
  const PixelRect box{static_cast<int>(std::clamp<int64_t>(x0, b.x0, b.x1)),
                      static_cast<int>(std::clamp<int64_t>(y1 - w, b.y0, b.y1)),
                      static_cast<int>(std::clamp<int64_t>(x0 + w, b.x0, b.x1)),
                      static_cast<int>(std::clamp<int64_t>(y1, b.y0, b.y1))};
  if (box.empty()) return;
  rasterize(ds, std::array<EdgePlane, 0>{}, box, point_attributes(a, ds.texture_units));
}

}  // namespace utahgl::raster
