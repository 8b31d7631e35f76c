// Colour clamping (§2.14.6); the colour sum (§3.9) is taken per fragment.
#pragma once

#include <glm/vec4.hpp>

#include "state/clamp.h"

namespace utahgl::geometry {

using utahgl::clamp01;

inline glm::vec4 clamp01(const glm::vec4& c) {
  return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)};
}

}  // namespace utahgl::geometry
