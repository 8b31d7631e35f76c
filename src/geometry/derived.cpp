#include "geometry/derived.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace utahgl::geometry {

void update_derived_state(Context& ctx) {
  if (!(ctx.dirty & kDirtyMatrices)) return;
  const glm::mat4& modelview = ctx.transform.modelview.top();
  DerivedState& d = ctx.derived;
  d.modelview_projection = ctx.transform.projection.top() * modelview;
  // §2.11.3: n' = n M^-1 with M the upper-left 3x3; for column vectors, M^-T n.
  d.normal_matrix = glm::inverseTranspose(glm::mat3(modelview));
  // §2.11.3: f = 1/sqrt(m31² + m32² + m33²) over the third row of M^-1, which is
  // the third column of its transpose.
  d.rescale_factor = 1.0f / glm::length(d.normal_matrix[2]);
  ctx.dirty &= ~kDirtyMatrices;
}

}  // namespace utahgl::geometry
