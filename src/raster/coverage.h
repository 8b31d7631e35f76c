// Coverage by fixed-point edge functions (8 sub-pixel bits, as llvmpipe),
// evaluated at pixel centres, block by block.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "fragment/fragment.h"
#include "raster/draw_state.h"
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

// Snaps to the sub-pixel grid rounding to nearest, ties to even, as llvmpipe
// does, then adds the test shift. False for NaN, infinity and out-of-range input.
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

// Per-pixel coverage of a block that straddles an edge; c holds the edge
// values at its lower-left pixel.
template <size_t N>
uint64_t block_coverage(const std::array<EdgePlane, N>& edges, const std::array<int64_t, N>& c) {
  uint64_t mask = 0;
  for (int j = 0; j < kBlock; ++j) {
    for (int i = 0; i < kBlock; ++i) {
      int64_t signs = 0;
      for (size_t k = 0; k < N; ++k) signs |= c[k] + edges[k].dcdx * i + edges[k].dcdy * j;
      mask |= static_cast<uint64_t>(~signs >> 63 & 1) << (kBlock * j + i);
    }
  }
  return mask;
}

}  // namespace detail

// Shades every pixel of box inside all edges, in aligned 8x8 blocks: blocks
// wholly outside an edge are skipped, blocks wholly inside all need no
// per-pixel test.
template <size_t N>
void rasterize(const DrawState& ds, const std::array<EdgePlane, N>& edges, const PixelRect& box,
               const fragment::Attributes& attributes) {
  constexpr int kBlock = detail::kBlock;
  const int ox = box.x0 & ~(kBlock - 1), oy = box.y0 & ~(kBlock - 1);
  std::array<int64_t, N> row_c, outer,
      inner;  // outer / inner: largest / smallest offset in a block
  for (size_t k = 0; k < N; ++k) {
    const EdgePlane& e = edges[k];
    row_c[k] = e.c + e.dcdx * ox + e.dcdy * oy;
    outer[k] = (kBlock - 1) * (std::max<int64_t>(e.dcdx, 0) + std::max<int64_t>(e.dcdy, 0));
    inner[k] = (kBlock - 1) * (std::min<int64_t>(e.dcdx, 0) + std::min<int64_t>(e.dcdy, 0));
  }
  for (int by = oy; by < box.y1; by += kBlock) {
    std::array<int64_t, N> c = row_c;
    for (int bx = ox; bx < box.x1; bx += kBlock) {
      bool outside = false, inside = true;
      for (size_t k = 0; k < N; ++k) {
        outside |= c[k] + outer[k] < 0;
        inside &= c[k] + inner[k] >= 0;
      }
      if (!outside) {
        uint64_t mask = detail::box_mask(box, bx, by);
        if (!inside) mask &= detail::block_coverage(edges, c);
        if (mask != 0) ds.shade(ds.target, attributes, bx, by, mask);
      }
      for (size_t k = 0; k < N; ++k) c[k] += edges[k].dcdx * kBlock;
    }
    for (size_t k = 0; k < N; ++k) row_c[k] += edges[k].dcdy * kBlock;
  }
}

}  // namespace utahgl::raster
