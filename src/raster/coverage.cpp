#include "raster/coverage.h"

#include <cmath>
#include <utility>

namespace utahgl::raster {

bool snap(const DrawState& ds, float x, float y, FixedPoint* out) {
  // The negated test also rejects NaN.
  if (!(std::fabs(x) <= kMaxCoordinate && std::fabs(y) <= kMaxCoordinate)) return false;
  // llvmpipe snaps in its top-down frame with pixel centres moved onto
  // integers, (x - 0.5, height - y - 0.5), computed in float: doing the same
  // reproduces its rounding, then the result is mirrored back.
  const float height = static_cast<float>(ds.framebuffer_height);
  const int64_t x_top_down = std::lrint((x - 0.5f) * static_cast<float>(kSubpixelOne));
  const int64_t y_top_down = std::lrint((height - y - 0.5f) * static_cast<float>(kSubpixelOne));
  out->x = x_top_down + kHalfPixel + ds.subpixel_shift_x;
  out->y = kSubpixelOne * ds.framebuffer_height - kHalfPixel - y_top_down + ds.subpixel_shift_y;
  return true;
}

int64_t cross(FixedPoint p, FixedPoint q, FixedPoint r) {
  return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
}

EdgePlane edge(FixedPoint p, FixedPoint q) {
  const int64_t a = p.y - q.y;  // d/dx of the edge function, per sub-pixel
  const int64_t b = q.x - p.x;  // d/dy
  // Fill rule (matches llvmpipe with OSMesa's bottom-up buffer): a centre
  // exactly on an edge belongs to the polygon when the edge is a left edge
  // or a horizontal bottom edge, so a shared edge is drawn exactly once.
  const bool inclusive = a > 0 || (a == 0 && b > 0);
  const int64_t c = b * (kHalfPixel - p.y) + a * (kHalfPixel - p.x);
  return {inclusive ? c : c - 1, a * kSubpixelOne, b * kSubpixelOne};
}

bool quad_edges(FixedPoint (&p)[4], std::array<EdgePlane, 4>& edges) {
  const int64_t area = cross(p[0], p[1], p[2]) + cross(p[0], p[2], p[3]);
  if (area == 0) return false;
  if (area < 0) std::swap(p[1], p[3]);
  edges = {edge(p[0], p[1]), edge(p[1], p[2]), edge(p[2], p[3]), edge(p[3], p[0])};
  return true;
}

PixelRect pixel_bounds(const FixedPoint* points, int count, const PixelRect& clip) {
  int64_t x_min = points[0].x, x_max = x_min, y_min = points[0].y, y_max = y_min;
  for (int i = 1; i < count; ++i) {
    x_min = std::min(x_min, points[i].x);
    x_max = std::max(x_max, points[i].x);
    y_min = std::min(y_min, points[i].y);
    y_max = std::max(y_max, points[i].y);
  }
  // First and one past the last pixel whose centre lies in [min, max].
  auto first = [](int64_t v) { return (v - kHalfPixel + kSubpixelOne - 1) >> kSubpixelBits; };
  auto past = [](int64_t v) { return ((v - kHalfPixel) >> kSubpixelBits) + 1; };
  return {static_cast<int>(std::max<int64_t>(first(x_min), clip.x0)),
          static_cast<int>(std::max<int64_t>(first(y_min), clip.y0)),
          static_cast<int>(std::min<int64_t>(past(x_max), clip.x1)),
          static_cast<int>(std::min<int64_t>(past(y_max), clip.y1))};
}

}  // namespace utahgl::raster
