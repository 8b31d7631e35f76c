// The fragment paths: one function per (depth function, depth writemask,
// colour format) that shades an 8x8 block row by row. Lanes are computed
// eight at a time in loops the compiler vectorises; coverage, the depth test
// and the writemasks become lane masks, so a pixel costs no branch.
#include <array>
#include <cmath>
#include <cstring>
#include <utility>

#include "fragment/fragment.h"
#include "framebuffer/pixel_format.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace utahgl::fragment {
namespace {

constexpr int kLanes = kBlockSize;
constexpr int kNoColor = kColorFormatCount;  // colour index of the paths that write no colour
constexpr GLenum kNoDepthTest = 0;

using LaneMask = std::array<uint32_t, kLanes>;  // all ones where a lane is live

// An attribute plane relative to the block: value at lane i of row j is
// a + dx i + dy j. Float keeps the lanes wide; the base is exact from double.
struct BlockPlane {
  float a, dx, dy;
};

BlockPlane block_plane(const Plane& p, int x, int y) {
  return {static_cast<float>(p.at(x + 0.5, y + 0.5)), static_cast<float>(p.dadx),
          static_cast<float>(p.dady)};
}

struct BlockPlanes {
  BlockPlane z, inv_w;
  std::array<BlockPlane, 4> color;
};

void evaluate(const BlockPlane& p, int row, float (&out)[kLanes]) {
  const float base = p.a + p.dy * static_cast<float>(row);
  for (int i = 0; i < kLanes; ++i) out[i] = base + p.dx * static_cast<float>(i);
}

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Round to nearest, ties to even, as llvmpipe's depth conversion (cvtps2dq).
void round_lanes(const float (&in)[kLanes], uint32_t (&out)[kLanes]) {
#if defined(__SSE2__)
  for (int i = 0; i < kLanes; i += 4) {
    const __m128i r = _mm_cvtps_epi32(_mm_loadu_ps(in + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), r);
  }
#else
  for (int i = 0; i < kLanes; ++i) out[i] = static_cast<uint32_t>(std::nearbyint(in[i]));
#endif
}

// §4.1.6: the comparison the depth function names, incoming against stored.
template <GLenum kFunc>
constexpr bool depth_passes(uint32_t incoming, uint32_t stored) {
  if constexpr (kFunc == GL_NEVER) return false;
  if constexpr (kFunc == GL_LESS) return incoming < stored;
  if constexpr (kFunc == GL_EQUAL) return incoming == stored;
  if constexpr (kFunc == GL_LEQUAL) return incoming <= stored;
  if constexpr (kFunc == GL_GREATER) return incoming > stored;
  if constexpr (kFunc == GL_NOTEQUAL) return incoming != stored;
  if constexpr (kFunc == GL_GEQUAL) return incoming >= stored;
  return true;  // GL_ALWAYS
}

// Loads lanes of a row; past the right edge of the buffer only live lanes are read.
template <typename T>
void load_row(const T* row, bool whole, uint32_t lanes, T (&out)[kLanes]) {
  if (whole) {
    std::memcpy(out, row, sizeof(out));
    return;
  }
  for (int i = 0; i < kLanes; ++i) out[i] = (lanes >> i) & 1 ? row[i] : T{};
}

template <typename T>
void store_row(T* row, bool whole, uint32_t lanes, const T (&in)[kLanes]) {
  if (whole) {
    std::memcpy(row, in, sizeof(in));
    return;
  }
  for (int i = 0; i < kLanes; ++i) {
    if ((lanes >> i) & 1) row[i] = in[i];
  }
}

// §2.11.1 and §4.1.6: depth test, then the depth writemask; clears the lanes that fail.
template <GLenum kFunc, bool kDepthWrite>
void depth_row(const Target& t, const BlockPlane& z_plane, int row, int x, int y, bool whole,
               uint32_t lanes, LaneMask& live) {
  float z[kLanes];
  evaluate(z_plane, row, z);
  for (int i = 0; i < kLanes; ++i) z[i] = clamp01(z[i]) * t.depth_scale;
  uint32_t incoming[kLanes];
  round_lanes(z, incoming);
  const int shift = t.depth_shift;
  for (int i = 0; i < kLanes; ++i) {
    incoming[i] = (incoming[i] << shift) | (incoming[i] >> (24 - shift));
  }

  uint32_t* depth = t.depth + static_cast<ptrdiff_t>(y) * t.width + x;
  uint32_t stored[kLanes];
  load_row(depth, whole, lanes, stored);
  for (int i = 0; i < kLanes; ++i) {
    live[i] &= 0u - static_cast<uint32_t>(depth_passes<kFunc>(incoming[i], stored[i]));
  }
  if constexpr (kDepthWrite) {
    for (int i = 0; i < kLanes; ++i) stored[i] = (incoming[i] & live[i]) | (stored[i] & ~live[i]);
    store_row(depth, whole, lanes, stored);
  }
}

// §3.5.1 perspective-correct colour, converted to 8 bits and packed in the
// buffer's byte order.
template <ColorFormat kFormat>
void color_words(const BlockPlanes& p, int row, uint32_t (&words)[kLanes]) {
  float w[kLanes];
  evaluate(p.inv_w, row, w);
  for (int i = 0; i < kLanes; ++i) w[i] = 1.0f / w[i];
  uint32_t c[4][kLanes];
  for (int k = 0; k < 4; ++k) {
    float v[kLanes];
    evaluate(p.color[k], row, v);
    for (int i = 0; i < kLanes; ++i) c[k][i] = float_to_unorm8(v[i] * w[i]);
  }
  for (int i = 0; i < kLanes; ++i) words[i] = pack_rgba8<kFormat>(c[0][i], c[1][i], c[2][i], c[3][i]);
}

// §4.2.2: the colour writemask and the surviving lanes select, per byte, the
// new value or the old one.
template <ColorFormat kFormat>
void color_row(const Target& t, const BlockPlanes& p, int row, int x, int y, bool whole,
               uint32_t lanes, const LaneMask& live) {
  uint32_t words[kLanes];
  color_words<kFormat>(p, row, words);
  constexpr int kBytes = layout(kFormat).bytes;
  uint8_t* dst = t.color + static_cast<ptrdiff_t>(y) * t.color_stride + x * kBytes;
  if constexpr (kBytes == 4) {
    uint32_t old[kLanes];
    load_row(reinterpret_cast<const uint32_t*>(dst), whole, lanes, old);
    for (int i = 0; i < kLanes; ++i) {
      const uint32_t m = live[i] & t.color_mask;
      old[i] = (words[i] & m) | (old[i] & ~m);
    }
    store_row(reinterpret_cast<uint32_t*>(dst), whole, lanes, old);
  } else {
    for (int i = 0; i < kLanes; ++i) {
      if (live[i] == 0) continue;
      uint8_t* pixel = dst + i * kBytes;
      const uint32_t old = load_pixel(pixel, kBytes);
      store_pixel(pixel, kBytes, (words[i] & t.color_mask) | (old & ~t.color_mask));
    }
  }
}

bool any(const LaneMask& live) {
  uint32_t acc = 0;
  for (uint32_t l : live) acc |= l;
  return acc != 0;
}

template <GLenum kFunc, bool kDepthWrite, int kColor>
void shade_block(const Target& t, const Attributes& a, int x, int y, uint64_t mask) {
  BlockPlanes p{block_plane(a.z, x, y), block_plane(a.inv_w, x, y), {}};
  for (int k = 0; k < 4; ++k) p.color[k] = block_plane(a.color_over_w[k], x, y);
  const bool whole = x + kLanes <= t.width;
  for (int row = 0; row < kBlockSize; ++row, mask >>= kLanes) {
    const uint32_t lanes = static_cast<uint32_t>(mask & 0xff);
    if (lanes == 0) continue;
    LaneMask live;
    for (int i = 0; i < kLanes; ++i) live[i] = 0u - ((lanes >> i) & 1);
    if constexpr (kFunc != kNoDepthTest) {
      depth_row<kFunc, kDepthWrite>(t, p.z, row, x, y + row, whole, lanes, live);
    }
    if constexpr (kColor != kNoColor) {
      if (any(live)) {
        color_row<static_cast<ColorFormat>(kColor)>(t, p, row, x, y + row, whole, lanes, live);
      }
    }
  }
}

// Paths indexed by depth mode (0: no test, 1 + func - GL_NEVER), depth
// writemask, colour variant (format or kNoColor).
constexpr int kDepthModes = 9;
constexpr int kColorVariants = kColorFormatCount + 1;
constexpr int kPathCount = kDepthModes * 2 * kColorVariants;

constexpr GLenum depth_mode_func(int mode) {
  return mode == 0 ? kNoDepthTest : GL_NEVER + static_cast<GLenum>(mode - 1);
}

template <size_t I>
constexpr BlockFn path_at() {
  constexpr int mode = I / (2 * kColorVariants);
  constexpr bool write = (I / kColorVariants) % 2 == 1;
  constexpr int color = I % kColorVariants;
  return &shade_block<depth_mode_func(mode), write && mode != 0, color>;
}

template <size_t... I>
constexpr std::array<BlockFn, kPathCount> make_paths(std::index_sequence<I...>) {
  return {path_at<I>()...};
}

constexpr std::array<BlockFn, kPathCount> kPaths = make_paths(std::make_index_sequence<kPathCount>{});

}  // namespace

BlockFn select_path(const PathKey& key) {
  const int mode = key.depth_test ? 1 + static_cast<int>(key.depth_func - GL_NEVER) : 0;
  const int write = key.depth_test && key.depth_write ? 1 : 0;
  const int color = key.color_write ? static_cast<int>(key.format) : kNoColor;
  return kPaths[(mode * 2 + write) * kColorVariants + color];
}

}  // namespace utahgl::fragment
