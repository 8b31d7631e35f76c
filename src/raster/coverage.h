// Coverage by fixed-point edge functions (8 sub-pixel bits, as llvmpipe),
// evaluated at pixel centres, block by block.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>

#include "fragment/fragment.h"
#include "fragment/lanes.h"
#include "raster/draw_state.h"
#include "raster/parallel.h"
#include "state/limits.h"

namespace utahgl::raster {

inline constexpr int64_t kSubpixelOne = 1 << kSubpixelBits;
inline constexpr int64_t kHalfPixel = kSubpixelOne / 2;

// No primitive geometry/ hands over reaches this far (pixels); beyond it the
// edge products could leave 64 bits, so such input is dropped.
inline constexpr float kMaxCoordinate = 1 << 20;

// A window position in 1/256 pixel; the centre of pixel (i, j) is (256 i + 128, 256 j + 128).
struct FixedPoint {
  int64_t x = 0, y = 0;
};

// Snaps to the sub-pixel grid rounding to nearest, ties to even, exactly as
// llvmpipe does, then adds the test shift. False for NaN, infinity and
// out-of-range input.
bool snap(const DrawState& ds, float x, float y, FixedPoint* out);

// Rounds to nearest, halves away from zero, in float as llvmpipe's util_iround.
inline int32_t round_half_away(float v) {
  return static_cast<int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f);
}

// Twice the signed area of triangle p q r in (1/256 pixel)^2; positive when counter-clockwise.
int64_t cross(FixedPoint p, FixedPoint q, FixedPoint r);

// An edge as a half-plane over pixel centres: pixel (i, j) lies inside when
// c + dcdx i + dcdy j >= 0.
struct EdgePlane {
  int64_t c = 0, dcdx = 0, dcdy = 0;
};

// The edge from p to q of a counter-clockwise polygon.
EdgePlane edge(FixedPoint p, FixedPoint q);

// The edges of the convex quadrilateral p, which is made counter-clockwise
// whichever way it winds; false when it has no area.
bool quad_edges(FixedPoint (&p)[4], std::array<EdgePlane, 4>& edges);

// Pixels whose centres the points' bounding box contains, clipped to clip.
PixelRect pixel_bounds(const FixedPoint* points, int count, const PixelRect& clip);

namespace detail {

constexpr int kBlock = fragment::kBlockSize;

// Bits of the block at (bx, by) whose pixels lie inside box.
inline uint64_t box_mask(const PixelRect& box, int bx, int by) {
  const int x_lo = std::max(box.x0 - bx, 0), x_hi = std::min(box.x1 - bx, kBlock);
  const int y_lo = std::max(box.y0 - by, 0), y_hi = std::min(box.y1 - by, kBlock);
  const uint64_t columns = ((1ull << x_hi) - 1) & ~((1ull << x_lo) - 1);
  const uint64_t rows =
      (y_hi == kBlock ? ~0ull : (1ull << (kBlock * y_hi)) - 1) & ~((1ull << (kBlock * y_lo)) - 1);
  return (columns * 0x0101010101010101ull) & rows;
}

// Across a block an edge straddles (and one row past it, where the stepping
// ends) its values stay within 22 (|dcdx| + |dcdy|) of zero; below this bound
// on |dcdx| + |dcdy| they fit 32-bit lanes.
inline constexpr int64_t kMaxLaneStep = int64_t{1} << 26;

inline bool fits_lanes(const EdgePlane& e) {
  return std::abs(e.dcdx) + std::abs(e.dcdy) <= kMaxLaneStep;
}

// Pixels of the block inside one edge it straddles; c is the edge's value at
// the block's lower-left pixel. Four pixels at a time when the values fit.
inline uint64_t edge_coverage(const EdgePlane& e, int64_t c, bool lanes) {
  uint64_t mask = 0;
  if (lanes) {
    using fragment::I32x4;
    const int32_t dx = static_cast<int32_t>(e.dcdx), dy = static_cast<int32_t>(e.dcdy);
    I32x4 left = static_cast<int32_t>(c) + I32x4{0, 1, 2, 3} * dx;
    I32x4 right = left + 4 * dx;
    for (int j = 0; j < kBlock; ++j, left += dy, right += dy) {
      const uint32_t outside = fragment::bits_of(reinterpret_cast<fragment::U32x4>(left)) |
                               fragment::bits_of(reinterpret_cast<fragment::U32x4>(right)) << 4;
      mask |= uint64_t{~outside & 0xffu} << (kBlock * j);
    }
    return mask;
  }
  for (int j = 0; j < kBlock; ++j) {
    for (int i = 0; i < kBlock; ++i) {
      const int64_t v = c + e.dcdx * i + e.dcdy * j;
      mask |= static_cast<uint64_t>(v >= 0) << (kBlock * j + i);
    }
  }
  return mask;
}

// §3.5.6: the block's pixels whose stipple bits are 1; the pattern repeats
// every 32 pixels from window (0, 0), and blocks are aligned to 8.
inline uint64_t stipple_mask(const uint32_t* stipple, int bx, int by) {
  uint64_t mask = 0;
  for (int j = 0; j < kBlock; ++j)
    mask |= uint64_t{(stipple[(by + j) & 31] >> (bx & 31)) & 0xffu} << (kBlock * j);
  return mask;
}

}  // namespace detail

// Keeps every pixel: the filter of primitives without a per-pixel rule of their own.
struct AllPixels {
  uint64_t operator()(int /*bx*/, int /*by*/) const { return ~0ull; }
};

// Antialiasing (§3.3, §3.4.2, §3.5.3): shades the pixels (x, y) of box for
// which cover(x, y, &c) holds, each with its coverage c in [0, 1], block by
// block through the general path (§3.11 multiplies it into alpha);
// filter(bx, by) masks each block's pixels, 0 skipping the block.
template <typename Cover, typename Filter = AllPixels>
void shade_covered(const DrawState& ds, const PixelRect& box, fragment::Attributes attributes,
                   const Cover& cover, const Filter& filter = {}) {
  constexpr int kBlock = detail::kBlock;
  alignas(16) std::array<float, fragment::kBlockPixels> values;
  attributes.pixels.coverage = values.data();
  const int ox = box.x0 & ~(kBlock - 1), oy = box.y0 & ~(kBlock - 1);
  for (int by = oy; by < box.y1; by += kBlock) {
    for (int bx = ox; bx < box.x1; bx += kBlock) {
      const uint64_t allowed = filter(bx, by);
      if (allowed == 0) continue;
      values.fill(0.0f);
      uint64_t mask = 0;
      const int x_hi = std::min(box.x1 - bx, kBlock), y_hi = std::min(box.y1 - by, kBlock);
      for (int j = std::max(box.y0 - by, 0); j < y_hi; ++j) {
        for (int i = std::max(box.x0 - bx, 0); i < x_hi; ++i) {
          const int k = kBlock * j + i;
          if (cover(bx + i, by + j, &values[k])) mask |= uint64_t{1} << k;
        }
      }
      mask &= allowed;
      if (mask != 0) ds.shade_general(ds.target, attributes, bx, by, mask);
    }
  }
}

// Shades every pixel of box inside all edges (and, given a stipple, whose
// stipple bit is set), in aligned 8x8 blocks: blocks wholly outside an edge
// are skipped, and only the edges a block straddles are tested per pixel;
// filter(bx, by) masks each block (line stipple). Only block rows first,
// first + step, ... are done.
template <size_t N, typename Filter = AllPixels>
void rasterize_rows(const DrawState& ds, const std::array<EdgePlane, N>& edges,
                    const PixelRect& box, const fragment::Attributes& attributes,
                    const uint32_t* stipple, int first, int step, const Filter& filter = {}) {
  constexpr int kBlock = detail::kBlock;
  const int ox = box.x0 & ~(kBlock - 1), oy = box.y0 & ~(kBlock - 1);
  // outer / inner: the largest / smallest offset from a block's lower-left pixel.
  std::array<int64_t, N> outer, inner;
  std::array<bool, N> lanes;
  for (size_t k = 0; k < N; ++k) {
    const EdgePlane& e = edges[k];
    outer[k] = (kBlock - 1) * (std::max<int64_t>(e.dcdx, 0) + std::max<int64_t>(e.dcdy, 0));
    inner[k] = (kBlock - 1) * (std::min<int64_t>(e.dcdx, 0) + std::min<int64_t>(e.dcdy, 0));
    lanes[k] = detail::fits_lanes(e);
  }
  for (int by = oy + first * kBlock; by < box.y1; by += step * kBlock) {
    std::array<int64_t, N> c;
    for (size_t k = 0; k < N; ++k) c[k] = edges[k].c + edges[k].dcdx * ox + edges[k].dcdy * by;
    for (int bx = ox; bx < box.x1; bx += kBlock) {
      bool outside = false;
      for (size_t k = 0; k < N; ++k) outside |= c[k] + outer[k] < 0;
      if (!outside) {
        uint64_t mask = detail::box_mask(box, bx, by) & filter(bx, by);
        if (stipple) mask &= detail::stipple_mask(stipple, bx, by);
        for (size_t k = 0; k < N && mask != 0; ++k) {
          if (c[k] + inner[k] < 0) mask &= detail::edge_coverage(edges[k], c[k], lanes[k]);
        }
        if (mask != 0) ds.shade(ds.target, attributes, bx, by, mask);
      }
      for (size_t k = 0; k < N; ++k) c[k] += edges[k].dcdx * kBlock;
    }
  }
}

// Boxes of at least this many pixels are worth sharing between threads.
inline constexpr int64_t kParallelPixels = 128 * 128;

template <size_t N, typename Filter>
struct RowsJob {
  const DrawState* ds;
  const std::array<EdgePlane, N>* edges;
  const PixelRect* box;
  const fragment::Attributes* attributes;
  const uint32_t* stipple;
  const Filter* filter;

  static void part(const void* data, int index, int parts) {
    const RowsJob& j = *static_cast<const RowsJob*>(data);
    rasterize_rows(*j.ds, *j.edges, *j.box, *j.attributes, j.stipple, index, parts, *j.filter);
  }
};

// Large boxes have their block rows dealt out to the raster threads.
template <size_t N, typename Filter = AllPixels>
void rasterize(const DrawState& ds, const std::array<EdgePlane, N>& edges, const PixelRect& box,
               const fragment::Attributes& attributes, const uint32_t* stipple = nullptr,
               const Filter& filter = {}) {
  const int64_t pixels = int64_t{box.x1 - box.x0} * (box.y1 - box.y0);
  if (pixels < kParallelPixels || raster_threads() == 1) {
    rasterize_rows(ds, edges, box, attributes, stipple, 0, 1, filter);
    return;
  }
  const RowsJob<N, Filter> job{&ds, &edges, &box, &attributes, stipple, &filter};
  run_parts(&RowsJob<N, Filter>::part, &job);
}

}  // namespace utahgl::raster
