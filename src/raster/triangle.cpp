// §3.5 polygon rasterization.
#include <algorithm>
#include <cmath>
#include <utility>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "raster/draw_state.h"
#include "raster/multisample.h"

namespace utahgl::raster {

float polygon_offset(const DrawState& ds, unsigned mode, const Vertex& a, const Vertex& b,
                     const Vertex& c) {
  const bool enabled = mode == GL_POINT  ? ds.offset_point
                       : mode == GL_LINE ? ds.offset_line
                                         : ds.offset_fill;
  if (!enabled) return 0.0f;
  // The plane's gradient as llvmpipe's setup computes it, in float.
  const float dx01 = a.x - b.x, dy01 = a.y - b.y, dz01 = a.z - b.z;
  const float dx20 = c.x - a.x, dy20 = c.y - a.y, dz20 = c.z - a.z;
  const float inv_area = 1.0f / (dx01 * dy20 - dy01 * dx20);
  const float dzdx = std::fabs((dz20 * dy01 - dy20 * dz01) * inv_area);
  const float dzdy = std::fabs((dx20 * dz01 - dz20 * dx01) * inv_area);
  return ds.offset_units + std::max(dzdx, dzdy) * ds.offset_factor;
}

void triangle(const DrawState& ds, const Vertex& a, const Vertex& b, const Vertex& c) {
  if (ds.multisample) return multisample_triangle(ds, a, b, c);
  const Vertex* v[3] = {&a, &b, &c};
  FixedPoint p[3];
  for (int i = 0; i < 3; ++i) {
    if (!snap(ds, v[i]->x, v[i]->y, &p[i])) return;
  }
  const int64_t area = cross(p[0], p[1], p[2]);
  if (area == 0) return;  // degenerate after snapping: covers no pixel centre
  if (area < 0) {
    // Either orientation arrives (geometry/ has culled); edges want counter-clockwise.
    std::swap(p[1], p[2]);
    std::swap(v[1], v[2]);
  }
  const PixelRect box = pixel_bounds(p, 3, ds.bounds);
  if (box.empty()) return;

  const std::array<EdgePlane, 3> edges = {edge(p[0], p[1]), edge(p[1], p[2]), edge(p[2], p[0])};
  fragment::Attributes attributes = polygon_attributes(v, p, ds.color_sum, ds.texture_units);
  // §3.5.5: the offset moves the depth plane; fragments clamp it to [0, 1].
  attributes.z.a0 += polygon_offset(ds, GL_FILL, a, b, c);
  rasterize(ds, edges, box, attributes, ds.stipple);
}

}  // namespace utahgl::raster
