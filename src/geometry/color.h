// Colour clamping (§2.14.6); the colour sum (§3.9) is taken per fragment.
#pragma once

#include <glm/vec4.hpp>

namespace utahgl::geometry {

// NaN becomes 0, so no undefined value reaches rasterization.
inline float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

inline glm::vec4 clamp01(const glm::vec4& c) {
  return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
}

}  // namespace utahgl::geometry
