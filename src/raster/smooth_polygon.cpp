// §3.5.3 polygon antialiasing (POLYGON_SMOOTH): a fragment for every pixel
// square the polygon's interior meets, its coverage the area of the
// intersection, computed exactly from the snapped vertices.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "raster/draw_state.h"
#include "raster/multisample.h"

namespace utahgl::raster {
namespace {

// A polygon's vertices after clipping: a triangle cut by the 6 frustum and
// 6 client planes has at most 3 + 12 (geometry/clip.h).
constexpr int kMaxVertices = 32;
constexpr int kMaxEdges = kMaxVertices + kMaxOutline;

// The edge from p to q of a counter-clockwise polygon as a function of the
// window position in 1/256 pixel, f = a x + b y + c, >= 0 on the inside.
struct Boundary {
  int64_t a = 0, b = 0, c = 0;

  int64_t at(int64_t x, int64_t y) const { return a * x + b * y + c; }
};

Boundary boundary(FixedPoint p, FixedPoint q) {
  const int64_t a = p.y - q.y, b = q.x - p.x;
  return {a, b, -(a * p.x + b * p.y)};
}

// A convex polygon in the frame of one pixel square, [0, 1]^2.
struct Piece {
  std::array<double, kMaxEdges + 8> u, v;
  int n = 0;
};

// Sutherland-Hodgman: keeps the part of `in` where g0 + gu u + gv v >= 0.
void clip(const Piece& in, double g0, double gu, double gv, Piece& out) {
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const int j = i + 1 == in.n ? 0 : i + 1;
    const double gi = g0 + gu * in.u[i] + gv * in.v[i];
    const double gj = g0 + gu * in.u[j] + gv * in.v[j];
    if (gi >= 0) {
      out.u[out.n] = in.u[i];
      out.v[out.n++] = in.v[i];
    }
    if ((gi >= 0) != (gj >= 0)) {
      const double t = gi / (gi - gj);
      out.u[out.n] = in.u[i] + t * (in.u[j] - in.u[i]);
      out.v[out.n++] = in.v[i] + t * (in.v[j] - in.v[i]);
    }
  }
}

double area(const Piece& p) {
  double twice = 0;
  for (int i = 0; i < p.n; ++i) {
    const int j = i + 1 == p.n ? 0 : i + 1;
    twice += p.u[i] * p.v[j] - p.u[j] * p.v[i];
  }
  return twice / 2;
}

struct Polygon {
  std::array<Boundary, kMaxEdges> edges;
  std::array<EdgePlane, kMaxVertices> diagonals;  // sampled at pixel centres
  int edge_count = 0, diagonal_count = 0;
  // With an outline: the fan's apex, the other ends of its diagonals, the
  // outline's orientation (+1 counter-clockwise, -1 clockwise) and the piece.
  FixedPoint apex;
  std::array<FixedPoint, kMaxOutline> rays;
  int ray_count = 0, orientation = 1, piece = -1;
};

// With an outline, the piece whose pixel (x, y) is: the number of diagonals
// its centre lies beyond, turning from the first vertex after the apex. Every
// piece computes the same number, so each pixel goes to exactly one.
bool owns(const Polygon& poly, int x, int y) {
  const FixedPoint centre{int64_t{x} * kSubpixelOne + kHalfPixel,
                          int64_t{y} * kSubpixelOne + kHalfPixel};
  int beyond = 0;
  for (int k = 0; k < poly.ray_count; ++k)
    beyond += poly.orientation * cross(poly.apex, poly.rays[k], centre) > 0;
  return beyond == poly.piece;
}

// The area of pixel (x, y) the polygon covers, in [0, 1]. A diagonal that
// splits a quad or polygon (§2.6.1) is no edge: with the outline, the pixels
// it crosses take the area of the whole polygon and go to one piece (owns);
// without it, to the side their centre lies on, by the fill rule of aliased
// polygons. Either way each pixel is drawn once.
float pixel_coverage(const Polygon& poly, int x, int y) {
  if (poly.piece >= 0 && !owns(poly, x, y)) return 0.0f;
  for (int k = 0; k < poly.diagonal_count; ++k) {
    const EdgePlane& d = poly.diagonals[k];
    if (d.c + d.dcdx * x + d.dcdy * y < 0) return 0.0f;
  }
  const int64_t x0 = int64_t{x} * kSubpixelOne, y0 = int64_t{y} * kSubpixelOne;
  Piece pieces[2];
  int current = -1;  // none yet: the whole square
  for (int k = 0; k < poly.edge_count; ++k) {
    const Boundary& e = poly.edges[k];
    const int64_t f00 = e.at(x0, y0), du = e.a * kSubpixelOne, dv = e.b * kSubpixelOne;
    const int64_t lo = f00 + std::min<int64_t>(du, 0) + std::min<int64_t>(dv, 0);
    const int64_t hi = f00 + std::max<int64_t>(du, 0) + std::max<int64_t>(dv, 0);
    if (hi <= 0) return 0.0f;  // outside, or touching it along a line
    if (lo >= 0) continue;     // wholly inside this edge
    if (current < 0) {
      pieces[0].u = {0, 1, 1, 0};
      pieces[0].v = {0, 0, 1, 1};
      pieces[0].n = 4;
      current = 0;
    }
    // Straddling: |f00| < |du| + |dv| < 2^38, exact in double.
    clip(pieces[current], static_cast<double>(f00), static_cast<double>(du),
         static_cast<double>(dv), pieces[1 - current]);
    current = 1 - current;
  }
  if (current < 0) return 1.0f;
  return std::clamp(static_cast<float>(area(pieces[current])), 0.0f, 1.0f);
}

// Pixels whose square meets the box of the points widened by `margin` pixels, within clip.
PixelRect touched_pixels(const FixedPoint* p, int n, int margin, const PixelRect& clip) {
  int64_t x_min = p[0].x, x_max = x_min, y_min = p[0].y, y_max = y_min;
  for (int i = 1; i < n; ++i) {
    x_min = std::min(x_min, p[i].x);
    x_max = std::max(x_max, p[i].x);
    y_min = std::min(y_min, p[i].y);
    y_max = std::max(y_max, p[i].y);
  }
  auto first = [](int64_t v) { return v >> kSubpixelBits; };
  auto past = [](int64_t v) { return (v + kSubpixelOne - 1) >> kSubpixelBits; };
  return {static_cast<int>(std::max<int64_t>(first(x_min) - margin, clip.x0)),
          static_cast<int>(std::max<int64_t>(first(y_min) - margin, clip.y0)),
          static_cast<int>(std::min<int64_t>(past(x_max) + margin, clip.x1)),
          static_cast<int>(std::min<int64_t>(past(y_max) + margin, clip.y1))};
}

// The whole polygon's edges for the coverage, and its diagonals' ends for
// the ownership of pixels; false when the outline does not snap or a triangle
// of its fan has no area (it would own pixels it cannot draw).
bool add_outline(const DrawState& ds, const PolygonOutline& outline, Polygon& poly) {
  std::array<FixedPoint, kMaxOutline> q;
  const int n = outline.n;
  int64_t twice_area = 0;
  for (int k = 0; k < n; ++k) {
    if (!snap(ds, outline.xy[2 * k], outline.xy[2 * k + 1], &q[k])) return false;
  }
  const int64_t first = cross(q[0], q[1], q[2]);
  for (int k = 2; k < n; ++k) {
    const int64_t a = cross(q[0], q[k - 1], q[k]);
    if (a == 0 || (a > 0) != (first > 0)) return false;  // every piece turns one way
    twice_area += a;
  }
  poly.orientation = twice_area > 0 ? 1 : -1;
  for (int k = 0; k < n; ++k) {
    const FixedPoint a = q[k], b = q[(k + 1) % n];
    if (a.x == b.x && a.y == b.y) continue;
    poly.edges[poly.edge_count++] = twice_area > 0 ? boundary(a, b) : boundary(b, a);
  }
  poly.apex = q[0];
  for (int k = 2; k + 1 < n; ++k) poly.rays[poly.ray_count++] = q[k];
  poly.piece = outline.piece;
  return true;
}

// §3.5.1: the attribute planes through the corners a, b, c (p: snapped).
fragment::Attributes planes(const DrawState& ds, const Vertex* a, const Vertex* b, const Vertex* c,
                            const FixedPoint (&p)[3]) {
  const Vertex* const v[3] = {a, b, c};
  fragment::Attributes attributes = polygon_attributes(v, p, ds.color_sum, ds.texture_units);
  attributes.z.a0 += polygon_offset(ds, GL_FILL, *a, *b, *c);  // §3.5.5
  return attributes;
}

}  // namespace

void smooth_polygon(const DrawState& ds, const Vertex* v, int n, uint32_t boundary_edges,
                    const PolygonOutline* outline) {
  if (ds.multisample) return multisample_polygon(ds, v, n, boundary_edges, outline);
  if (n < 3 || n > kMaxVertices) return;
  FixedPoint p[kMaxVertices];
  for (int k = 0; k < n; ++k) {
    if (!snap(ds, v[k].x, v[k].y, &p[k])) return;
  }
  // Twice the signed area, and the fan triangle (0, k - 1, k) of the largest
  // area, whose corners give the attribute planes.
  int64_t twice_area = 0, best = 0;
  int best_k = 0;
  for (int k = 2; k < n; ++k) {
    const int64_t a = cross(p[0], p[k - 1], p[k]);
    twice_area += a;
    if (std::abs(a) > best) best = std::abs(a), best_k = k;
  }
  if (twice_area == 0 || best_k == 0) return;
  const bool ccw = twice_area > 0;
  // Counter-clockwise order: vertex `order(k)`; the edge from order(k) to
  // order(k + 1) is the caller's edge `edge_of(k)`.
  auto order = [&](int k) { return ccw ? k : n - 1 - k; };
  auto edge_of = [&](int k) { return ccw ? k : (2 * n - 2 - k) % n; };
  Polygon poly;
  const bool whole =
      outline && outline->n >= 3 && outline->n <= kMaxOutline && add_outline(ds, *outline, poly);
  for (int k = 0; k < n && !whole; ++k) {
    const FixedPoint a = p[order(k)], b = p[order((k + 1) % n)];
    if (a.x == b.x && a.y == b.y) continue;  // no edge: clipping can repeat a vertex
    if ((boundary_edges >> edge_of(k)) & 1u) {
      poly.edges[poly.edge_count++] = boundary(a, b);
    } else {
      poly.diagonals[poly.diagonal_count++] = edge(a, b);
    }
  }
  // A piece may own pixels just outside its own triangle (near the apex).
  const PixelRect box = touched_pixels(p, n, whole ? 2 : 0, ds.bounds);
  if (box.empty()) return;
  // Counter-clockwise, as triangle() orders them.
  const bool turn = cross(p[0], p[best_k - 1], p[best_k]) > 0;
  const int i1 = turn ? best_k - 1 : best_k, i2 = turn ? best_k : best_k - 1;
  const FixedPoint corners[3] = {p[0], p[i1], p[i2]};
  auto cover = [&poly](int x, int y, float* c) {
    *c = pixel_coverage(poly, x, y);
    return *c > 0.0f;
  };
  auto stipple = [&ds](int bx, int by) {  // §3.5.2
    return ds.stipple ? detail::stipple_mask(ds.stipple, bx, by) : ~uint64_t{0};
  };
  shade_covered(ds, box, planes(ds, &v[0], &v[i1], &v[i2], corners), cover, stipple);
}

}  // namespace utahgl::raster
