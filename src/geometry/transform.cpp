#include "geometry/transform.h"

#include <glm/geometric.hpp>

namespace utahgl::geometry {

void transform_points(const glm::mat4& m, std::span<const glm::vec4> in,
                      std::vector<glm::vec4>& out) {
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = m * in[i];
}

void transform_normals(const DerivedState& derived, const TransformState& transform,
                       std::span<const glm::vec3> in, std::vector<glm::vec3>& out) {
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) out[i] = derived.normal_matrix * in[i];
  // §2.11.3: rescaling before normalizing would change nothing, so it is skipped.
  if (transform.normalize) {
    for (glm::vec3& n : out) n = glm::normalize(n);
  } else if (transform.rescale_normal) {
    for (glm::vec3& n : out) n *= derived.rescale_factor;
  }
}

}  // namespace utahgl::geometry
