// Four pixels at a time with the GCC / Clang vector extensions: SSE2 on
// x86-64, NEON on ARM, without intrinsics. Comparisons give all-ones lanes.
// Everything is forced inline: the fragment paths must be single functions.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace utahgl::fragment {

inline constexpr int kLanes = 4;

using F32x4 = float __attribute__((vector_size(16)));
using I32x4 = int32_t __attribute__((vector_size(16)));
using U32x4 = uint32_t __attribute__((vector_size(16)));

[[gnu::always_inline]] inline U32x4 mask_of(I32x4 comparison) {
  return reinterpret_cast<U32x4>(comparison);
}

constexpr U32x4 lanes_of(uint32_t b) {
  return U32x4{0u - (b & 1), 0u - ((b >> 1) & 1), 0u - ((b >> 2) & 1), 0u - ((b >> 3) & 1)};
}

inline constexpr U32x4 kLaneMasks[16] = {lanes_of(0),  lanes_of(1),  lanes_of(2),  lanes_of(3),
                                         lanes_of(4),  lanes_of(5),  lanes_of(6),  lanes_of(7),
                                         lanes_of(8),  lanes_of(9),  lanes_of(10), lanes_of(11),
                                         lanes_of(12), lanes_of(13), lanes_of(14), lanes_of(15)};

// Lanes whose bit is set in bits (four bits).
[[gnu::always_inline]] inline U32x4 lane_mask(uint32_t bits) { return kLaneMasks[bits]; }

[[gnu::always_inline]] inline U32x4 select(U32x4 mask, U32x4 if_set, U32x4 if_clear) {
  return (if_set & mask) | (if_clear & ~mask);
}

// NaN becomes 0.
[[gnu::always_inline]] inline F32x4 clamp01(F32x4 v) {
#if defined(__SSE2__)
  // maxps returns its second operand when either is NaN.
  return _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
#else
  v = v > 0.0f ? v : F32x4{};
  return v < 1.0f ? v : F32x4{} + 1.0f;
#endif
}

// Round to nearest, ties to even, for v in [0, 2^24).
[[gnu::always_inline]] inline U32x4 round_to_uint(F32x4 v) {
#if defined(__SSE2__)
  return reinterpret_cast<U32x4>(_mm_cvtps_epi32(v));
#else
  // Below 2^23 adding and subtracting 2^23 rounds in the default mode; above
  // it v is integral.
  constexpr float kTwo23 = 8388608.0f;
  const F32x4 rounded = v < kTwo23 ? (v + kTwo23) - kTwo23 : v;
  return reinterpret_cast<U32x4>(__builtin_convertvector(rounded, I32x4));
#endif
}

// One bit per lane, lane 0 lowest; the inverse of lane_mask.
[[gnu::always_inline]] inline uint32_t bits_of(U32x4 mask) {
#if defined(__SSE2__)
  return static_cast<uint32_t>(_mm_movemask_ps(reinterpret_cast<__m128>(mask)));
#else
  uint32_t bits = 0;
  for (int i = 0; i < kLanes; ++i) bits |= (mask[i] >> 31) << i;
  return bits;
#endif
}

[[gnu::always_inline]] inline U32x4 load(const void* p) {
  U32x4 v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

[[gnu::always_inline]] inline void store(void* p, U32x4 v) { std::memcpy(p, &v, sizeof(v)); }

}  // namespace utahgl::fragment
