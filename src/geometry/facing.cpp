#include "geometry/facing.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace utahgl::geometry {

double orientation(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
  // In double, so that the products of huge coordinates cannot overflow.
  const glm::dvec3 p(a.x, a.y, a.w), q(b.x, b.y, b.w), r(c.x, c.y, c.w);
  return glm::dot(p, glm::cross(q, r));
}

}  // namespace utahgl::geometry
