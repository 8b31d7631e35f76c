// §3.4 line segments of width 1, with the diamond-exit rule as llvmpipe
// approximates it: the segment becomes a one-pixel-wide parallelogram along
// its major axis whose ends are moved so that a pixel is drawn when the
// segment leaves its diamond (§3.4.1).
#include <cmath>
#include <utility>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "raster/draw_state.h"

namespace utahgl::raster {
namespace {

// llvmpipe works top-down (y' = height - y) with pixel centres on integers;
// its tests compare against pixel-centre ties, so they run in that frame.
struct TopDownPoint {
  float x, y;
};

// llvmpipe's line setup rounds halves away from zero (util_iround), unlike its triangles.
int32_t snap_top_down(float v) { return round_half_away(v * kSubpixelOne); }

bool non_negative(float v) { return v >= 0.0f; }

float fraction(float v) { return v - std::floor(v); }

// The parallelogram corners in llvmpipe's fixed-point frame.
struct Corners {
  int32_t x[4], y[4];
};

Corners x_major_corners(TopDownPoint v1, TopDownPoint v2, float dx, float dy) {
  float x1diff = v1.x - std::floor(v1.x) - 0.5f, y1diff = v1.y - std::floor(v1.y) - 0.5f;
  float x2diff = v2.x - std::floor(v2.x) - 0.5f, y2diff = v2.y - std::floor(v2.y) - 0.5f;
  const float dydx = dy / dx;
  if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;

  bool draw_start;
  if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
    draw_start = true;  // starts inside its diamond
  } else if (non_negative(x1diff) == non_negative(-dx)) {
    draw_start = false;
  } else if (non_negative(-y1diff) != non_negative(dy)) {
    draw_start = true;
  } else {
    const float y_intersect = fraction(v1.y) + x1diff * dydx;
    draw_start = y_intersect < 1.0f && y_intersect > 0.0f;
  }

  bool draw_end;
  if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
    draw_end = false;  // ends inside its diamond, which it never leaves
  } else if (non_negative(x2diff) != non_negative(-dx)) {
    draw_end = false;
  } else if (non_negative(-y2diff) == non_negative(dy)) {
    draw_end = true;
  } else {
    const float y_intersect = fraction(v2.y) + x2diff * dydx;
    draw_end = y_intersect < 1.0f && y_intersect > 0.0f;
  }

  // Whether the parallelogram already covers each end's pixel.
  const bool will_draw_start = non_negative(-x1diff) != non_negative(dx);
  const bool will_draw_end = non_negative(x2diff) == non_negative(-dx) || x2diff == 0.0f;
  float x_offset = 0.0f, y_offset = 0.0f, x_offset_end = 0.0f, y_offset_end = 0.0f;
  if (dx < 0.0f) {
    std::swap(v1, v2);  // v1 becomes the right end
    if (will_draw_start != draw_start) {
      x_offset_end = -x1diff - 0.5f;
      y_offset_end = x_offset_end * dydx;
    }
    if (will_draw_end != draw_end) {
      x_offset = -x2diff - 0.5f;
      y_offset = x_offset * dydx;
    }
  } else {
    if (will_draw_start != draw_start) {
      x_offset = -x1diff + 0.5f;
      y_offset = x_offset * dydx;
    }
    if (will_draw_end != draw_end) {
      x_offset_end = -x2diff + 0.5f;
      y_offset_end = x_offset_end * dydx;
    }
  }
  const int32_t half = kHalfPixel;
  const int32_t x0 = snap_top_down(v1.x + x_offset - 0.5f);
  const int32_t x1 = snap_top_down(v2.x + x_offset_end - 0.5f);
  const int32_t y0 = snap_top_down(v1.y + y_offset - 0.5f);
  const int32_t y1 = snap_top_down(v2.y + y_offset_end - 0.5f);
  return {{x0, x1, x1, x0}, {y0 - half, y1 - half, y1 + half, y0 + half}};
}

Corners y_major_corners(TopDownPoint v1, TopDownPoint v2, float dx, float dy) {
  float x1diff = v1.x - std::floor(v1.x) - 0.5f, y1diff = v1.y - std::floor(v1.y) - 0.5f;
  float x2diff = v2.x - std::floor(v2.x) - 0.5f, y2diff = v2.y - std::floor(v2.y) - 0.5f;
  const float dxdy = dx / dy;
  if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;

  bool draw_start;
  if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
    draw_start = true;
  } else if (non_negative(-y1diff) == non_negative(dy)) {
    draw_start = false;
  } else if (non_negative(x1diff) != non_negative(-dx)) {
    draw_start = true;
  } else {
    const float x_intersect = fraction(v1.x) + y1diff * dxdy;
    draw_start = x_intersect < 1.0f && x_intersect > 0.0f;
  }

  bool draw_end;
  if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
    draw_end = false;
  } else if (non_negative(-y2diff) != non_negative(dy)) {
    draw_end = false;
  } else if (non_negative(x2diff) == non_negative(-dx)) {
    draw_end = true;
  } else {
    const float x_intersect = fraction(v2.x) + y2diff * dxdy;
    draw_end = x_intersect < 1.0f && x_intersect >= 0.0f;
  }

  const bool will_draw_start = non_negative(y1diff) == non_negative(dy);
  const bool will_draw_end = non_negative(-y2diff) == non_negative(dy) || y2diff == 0.0f;
  float x_offset = 0.0f, y_offset = 0.0f, x_offset_end = 0.0f, y_offset_end = 0.0f;
  if (dy > 0.0f) {
    std::swap(v1, v2);  // v1 becomes the upper end (smaller y')
    if (will_draw_start != draw_start) {
      y_offset_end = -y1diff + 0.5f;
      x_offset_end = y_offset_end * dxdy;
    }
    if (will_draw_end != draw_end) {
      y_offset = -y2diff + 0.5f;
      x_offset = y_offset * dxdy;
    }
  } else {
    if (will_draw_start != draw_start) {
      y_offset = -y1diff - 0.5f;
      x_offset = y_offset * dxdy;
    }
    if (will_draw_end != draw_end) {
      y_offset_end = -y2diff - 0.5f;
      x_offset_end = y_offset_end * dxdy;
    }
  }
  const int32_t half = kHalfPixel;
  const int32_t x0 = snap_top_down(v1.x + x_offset - 0.5f);
  const int32_t x1 = snap_top_down(v2.x + x_offset_end - 0.5f);
  const int32_t y0 = snap_top_down(v1.y + y_offset - 0.5f);
  const int32_t y1 = snap_top_down(v2.y + y_offset_end - 0.5f);
  return {{x0 - half, x1 - half, x1 + half, x0 + half}, {y0, y1, y1, y0}};
}

bool in_range(const Vertex& v) {
  return std::fabs(v.x) <= kMaxCoordinate && std::fabs(v.y) <= kMaxCoordinate;
}

}  // namespace

void line(const DrawState& ds, const Vertex& a, const Vertex& b) {
  if (!in_range(a) || !in_range(b)) return;  // also drops NaN
  const float height = static_cast<float>(ds.framebuffer_height);
  const TopDownPoint v1{a.x, height - a.y}, v2{b.x, height - b.y};
  const float dx = v1.x - v2.x, dy = v1.y - v2.y;
  if (dx * dx + dy * dy == 0.0f) return;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const Corners k = x_major ? x_major_corners(v1, v2, dx, dy) : y_major_corners(v1, v2, dx, dy);

  // Back to bottom-up window coordinates with centres at 256 i + 128.
  const int64_t mirror = kSubpixelOne * ds.framebuffer_height - kHalfPixel;
  FixedPoint p[4];
  for (int i = 0; i < 4; ++i) {
    p[i] = {k.x[i] + kHalfPixel + ds.subpixel_shift_x, mirror - k.y[i] + ds.subpixel_shift_y};
  }
  const int64_t area = cross(p[0], p[1], p[2]) + cross(p[0], p[2], p[3]);
  if (area == 0) return;
  if (area < 0) std::swap(p[1], p[3]);
  const PixelRect box = pixel_bounds(p, 4, ds.bounds);
  if (box.empty()) return;
  const std::array<EdgePlane, 4> edges = {edge(p[0], p[1]), edge(p[1], p[2]), edge(p[2], p[3]),
                                          edge(p[3], p[0])};
  rasterize(ds, edges, box, line_attributes(a, b, x_major));
}

}  // namespace utahgl::raster
