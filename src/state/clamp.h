// Clamping to [0, 1] as the clamped GL types and §2.14.6 ask; NaN becomes 0,
// so no undefined value travels further.
#pragma once

namespace utahgl {

template <typename T>
constexpr T clamp01(T v) {
  return v > T(0) ? (v < T(1) ? v : T(1)) : T(0);
}

}  // namespace utahgl
