// §3.4 line segments, with the diamond-exit rule as llvmpipe approximates it:
// the segment becomes a parallelogram along its major axis, as many pixels
// across as the line is wide (§3.4.2), whose ends are moved so that a pixel is
// drawn when the segment leaves its diamond (§3.4.1).
#include <algorithm>
#include <cmath>
#include <utility>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "raster/draw_state.h"
#include "raster/multisample.h"
#include "raster/smooth.h"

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

// The fragment rule of §3.4.1 is stated per axis: a segment is x-major when |Δx| ≥ |Δy|
// and y-major otherwise, and the rule treats the major axis (one fragment per column or
// row) and the minor axis differently. The rule below works in (major, minor) coordinates
// so the same code serves both.
struct MajorMinor {
  float major, minor;
};

struct MajorAxis {
  bool is_x;
  // llvmpipe's end test counts a crossing exactly on the end pixel's left edge
  // (y-major) but not one exactly on its top edge (x-major; unreachable there).
  bool end_exit_includes_minor_floor;

  MajorMinor split(TopDownPoint p) const {
    return is_x ? MajorMinor{p.x, p.y} : MajorMinor{p.y, p.x};
  }
  // §3.4.1's sign tests are in window coordinates, which the top-down frame mirrors in y:
  // "non-negative in window coordinates" is v ≥ 0 along x but -v ≥ 0 along y. This also
  // fixes which side a value of exactly zero falls on.
  bool major_window_non_negative(float v) const { return non_negative(is_x ? v : -v); }
  bool minor_window_non_negative(float v) const { return non_negative(is_x ? -v : v); }
};

constexpr MajorAxis kXMajor{true, false};
constexpr MajorAxis kYMajor{false, true};

// One end of the segment measured against its fragment's diamond (§3.4.1's R_f, the
// points within 1/2 of the fragment centre in |Δx| + |Δy|).
struct EndInDiamond {
  MajorMinor p;                      // the end point itself
  float major_offset, minor_offset;  // from the fragment centre
};

EndInDiamond measure(MajorMinor p) {
  return {p, p.major - std::floor(p.major) - 0.5f, p.minor - std::floor(p.minor) - 0.5f};
}

bool inside_diamond(const EndInDiamond& e) {
  return std::fabs(e.major_offset) + std::fabs(e.minor_offset) < 0.5f;
}

// Where the segment crosses the line through the fragment centre perpendicular to the
// major axis, as a fraction of the minor pixel; within the pixel it passes through the
// diamond and so exits it.
float minor_crossing(const EndInDiamond& e, float slope) {
  return fraction(e.p.minor) + e.major_offset * slope;
}

// The segment's direction of travel (from the start towards the end) in window terms.
struct Travel {
  float major_delta;  // start minus end, in the top-down frame
  float slope;        // minor per major
  bool major_positive, minor_positive;
};

// §3.4.1: the start fragment is produced when the segment exits the start's diamond.
bool start_fragment_drawn(const MajorAxis& axis, const EndInDiamond& s, const Travel& t) {
  // Starting inside the diamond, the segment must exit it.
  if (inside_diamond(s)) return true;
  // Starting ahead of the centre along the major axis, it moves away from the diamond.
  if (axis.major_window_non_negative(s.major_offset) == t.major_positive) return false;
  // Starting behind the centre on both axes, it runs through the diamond.
  if (axis.minor_window_non_negative(s.minor_offset) != t.minor_positive) return true;
  const float crossing = minor_crossing(s, t.slope);
  return crossing < 1.0f && crossing > 0.0f;
}

// §3.4.1: the end fragment is produced only when the segment exits the end's diamond
// before reaching the end; an end inside its diamond never leaves it.
bool end_fragment_drawn(const MajorAxis& axis, const EndInDiamond& e, const Travel& t) {
  if (inside_diamond(e)) return false;
  // Ending short of the centre along the major axis, it has not exited.
  if (axis.major_window_non_negative(e.major_offset) != t.major_positive) return false;
  // Ending past the centre on both axes, it has run through the diamond.
  if (axis.minor_window_non_negative(e.minor_offset) == t.minor_positive) return true;
  const float crossing = minor_crossing(e, t.slope);
  return crossing < 1.0f &&
         (axis.end_exit_includes_minor_floor ? crossing >= 0.0f : crossing > 0.0f);
}

// The parallelogram spans the major axis from end to end; by itself it covers an end's
// fragment when that fragment's centre lies ahead of the start, or not beyond the end.
bool parallelogram_covers_start(const MajorAxis& axis, const EndInDiamond& s, const Travel& t) {
  return axis.major_window_non_negative(-s.major_offset) == t.major_positive;
}

bool parallelogram_covers_end(const MajorAxis& axis, const EndInDiamond& e, const Travel& t) {
  return axis.major_window_non_negative(e.major_offset) == t.major_positive ||
         e.major_offset == 0.0f;
}

// Where the parallelogram ends, in the frame with pixel centres on integers. When its own coverage
// of the end's fragment disagrees with §3.4.1, the end slides along the segment to the edge of its
// pixel column (or row) that the segment enters through.
MajorMinor parallelogram_end(const EndInDiamond& e, bool slide, const Travel& t) {
  float major_shift = 0.0f, minor_shift = 0.0f;
  if (slide) {
    major_shift = -e.major_offset + (t.major_delta > 0.0f ? 0.5f : -0.5f);
    minor_shift = major_shift * t.slope;
  }
  return {e.p.major + major_shift - 0.5f, e.p.minor + minor_shift - 0.5f};
}

Corners diamond_exit_corners(const MajorAxis& axis, TopDownPoint start, TopDownPoint end,
                             int width) {
  const MajorMinor a = axis.split(start), b = axis.split(end);
  const float major_delta = a.major - b.major, minor_delta = a.minor - b.minor;
  const Travel travel{major_delta, minor_delta / major_delta,
                      axis.major_window_non_negative(-major_delta),
                      axis.minor_window_non_negative(-minor_delta)};
  const EndInDiamond s = measure(a);
  EndInDiamond e = measure(b);
  // An end exactly on a minor pixel boundary, reached from the pixel with the smaller
  // frame coordinate, is measured against the pixel it arrives from, not the next one.
  if (e.minor_offset == -0.5f && minor_delta < 0.0f) e.minor_offset = 0.5f;

  const bool slide_start =
      parallelogram_covers_start(axis, s, travel) != start_fragment_drawn(axis, s, travel);
  const bool slide_end =
      parallelogram_covers_end(axis, e, travel) != end_fragment_drawn(axis, e, travel);
  MajorMinor first = parallelogram_end(s, slide_start, travel);
  MajorMinor second = parallelogram_end(e, slide_end, travel);
  // The corners run from the end with the greater window coordinate on the major axis.
  if (travel.major_positive) std::swap(first, second);

  const int32_t major0 = snap_top_down(first.major), major1 = snap_top_down(second.major);
  const int32_t minor0 = snap_top_down(first.minor), minor1 = snap_top_down(second.minor);
  // §3.4.2: w fragments per major column or row, centred on the segment.
  const int32_t half = width * kHalfPixel;
  Corners k;
  int32_t* along = axis.is_x ? k.x : k.y;
  int32_t* across = axis.is_x ? k.y : k.x;
  const int32_t along_values[4] = {major0, major1, major1, major0};
  const int32_t across_values[4] = {minor0 - half, minor1 - half, minor1 + half, minor0 + half};
  for (int i = 0; i < 4; ++i) {
    along[i] = along_values[i];
    across[i] = across_values[i];
  }
  return k;
}

// §3.4.2: the stipple keeps fragment k of the segment (counted from its start
// along the major axis; a wide line's whole column or row goes with it) when
// bit floor((s + k) / r) mod 16 of the pattern is 1.
struct StippleFilter {
  const LineStipple* stipple;
  bool x_major;
  bool forward;         // travelling towards greater window coordinates
  int64_t first, past;  // the pixel columns (rows) the segment covers

  bool keeps(int64_t pixel) const {
    const int64_t k = forward ? pixel - first : past - 1 - pixel;
    if (k < 0) return false;  // before the segment's start (the block reaches past it)
    const int64_t bit = (stipple->counter + k) / stipple->factor % 16;
    return (stipple->pattern >> bit) & 1u;
  }
  uint64_t operator()(int bx, int by) const {
    constexpr int kBlock = fragment::kBlockSize;
    uint64_t lanes = 0;
    for (int i = 0; i < kBlock; ++i) lanes |= uint64_t{keeps((x_major ? bx : by) + i)} << i;
    if (x_major) return lanes * 0x0101010101010101ull;  // the same columns in every row
    uint64_t mask = 0;
    for (int j = 0; j < kBlock; ++j) mask |= ((lanes >> j) & 1u ? 0xffull : 0ull) << (kBlock * j);
    return mask;
  }
};

// The pixels whose centres lie between the parallelogram's ends along the major
// axis: its ends are edges across that axis, which take centres on the left
// (bottom) end and not on the right (top) one.
StippleFilter stipple_filter(const DrawState& ds, const FixedPoint (&p)[4], bool x_major,
                             bool forward) {
  int64_t lo = x_major ? p[0].x : p[0].y, hi = lo;
  for (const FixedPoint& q : p) {
    lo = std::min(lo, x_major ? q.x : q.y);
    hi = std::max(hi, x_major ? q.x : q.y);
  }
  auto first_at_or_after = [](int64_t v) {
    return (v - kHalfPixel + kSubpixelOne - 1) >> kSubpixelBits;
  };
  return {&ds.line_stipple, x_major, forward, first_at_or_after(lo), first_at_or_after(hi)};
}

bool in_range(const Vertex& v) {
  return std::fabs(v.x) <= kMaxCoordinate && std::fabs(v.y) <= kMaxCoordinate;
}

}  // namespace

void line(const DrawState& ds, const Vertex& a, const Vertex& b) {
  if (ds.multisample) return multisample_line(ds, a, b);
  if (ds.line_smooth) {
    smooth_line(ds, a, b);
    return;
  }
  if (!in_range(a) || !in_range(b)) return;  // also drops NaN
  const float height = static_cast<float>(ds.framebuffer_height);
  const TopDownPoint v1{a.x, height - a.y}, v2{b.x, height - b.y};
  const float dx = v1.x - v2.x, dy = v1.y - v2.y;
  if (dx * dx + dy * dy == 0.0f) return;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const Corners k = diamond_exit_corners(x_major ? kXMajor : kYMajor, v1, v2, ds.line_width);

  // Back to bottom-up window coordinates with centres at 256 i + 128.
  const int64_t mirror = kSubpixelOne * ds.framebuffer_height - kHalfPixel;
  FixedPoint p[4];
  for (int i = 0; i < 4; ++i) {
    p[i] = {k.x[i] + kHalfPixel + ds.subpixel_shift_x, mirror - k.y[i] + ds.subpixel_shift_y};
  }
  std::array<EdgePlane, 4> edges;
  if (!quad_edges(p, edges)) return;
  const PixelRect box = pixel_bounds(p, 4, ds.bounds);
  const fragment::Attributes attributes =
      line_attributes(a, b, x_major, ds.color_sum, ds.texture_units);
  if (!ds.line_stipple.enabled) {
    if (!box.empty()) rasterize(ds, edges, box, attributes);
    return;
  }
  // §3.4.2: s counts the fragments of the segment; those the window clips count too, as
  // in llvmpipe, whose stipple works on the segment before it reaches the window.
  const StippleFilter filter = stipple_filter(ds, p, x_major, x_major ? b.x > a.x : b.y > a.y);
  if (!box.empty()) rasterize(ds, edges, box, attributes, nullptr, filter);
  ds.line_stipple.counter += std::max<int64_t>(filter.past - filter.first, 0);
}

void reset_line_stipple(const DrawState& ds) {
  if (ds.multisample) multisample_reset_line_stipple(ds);
  ds.line_stipple.counter = 0;
}

}  // namespace utahgl::raster
