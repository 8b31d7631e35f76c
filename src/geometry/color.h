// Colour clamping (§2.14.6) and the colour sum (§3.9).
#pragma once

#include <glm/vec4.hpp>

namespace utahgl::geometry {

// NaN becomes 0, so no undefined value reaches rasterization.
inline float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

inline glm::vec4 clamp01(const glm::vec4& c) {
  return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
}

// §3.9: the secondary colour's RGB is added to the primary's; its alpha is not.
inline glm::vec4 color_sum(const glm::vec4& primary, const glm::vec4& secondary) {
  return {clamp01(primary.r + secondary.r), clamp01(primary.g + secondary.g),
          clamp01(primary.b + secondary.b), primary.a};
}

}  // namespace utahgl::geometry
