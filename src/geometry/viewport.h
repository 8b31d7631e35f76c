// §2.11.1: perspective division and the viewport transformation.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "state/context.h"

namespace utahgl::geometry {

// Window coordinates are ndc * scale + translate.
struct Viewport {
  glm::vec3 scale{1.0f};
  glm::vec3 translate{0.0f};
};

Viewport make_viewport(const TransformState& transform);

// Window x, y, z and 1/w_clip; z clamped to [0, 1] against rounding at the near
// and far planes.
glm::vec4 to_window(const Viewport& viewport, const glm::vec4& clip);

void to_window(const Viewport& viewport, std::span<const glm::vec4> clip,
               std::vector<glm::vec4>& out);

}  // namespace utahgl::geometry
