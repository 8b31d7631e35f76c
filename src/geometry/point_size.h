// §3.3 (GL 1.4): the size each point takes to rasterization, from the point
// size, the distance attenuation and the size clamp.
#pragma once

#include <algorithm>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "state/context.h"

namespace utahgl::geometry {

class PointSizer {
 public:
  explicit PointSizer(const Context& ctx);

  // The derived size of a point at object position p.
  float operator()(const glm::vec4& p) const;

 private:
  glm::mat4 modelview_;
  glm::vec3 attenuation_;
  float size_, min_, max_;
  bool attenuated_;
};

}  // namespace utahgl::geometry
