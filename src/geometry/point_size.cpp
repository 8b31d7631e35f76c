#include "geometry/point_size.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace utahgl::geometry {

// The clamp bounds combine POINT_SIZE_MIN/MAX with the supported range (as
// Mesa, with the maximum winning when they cross). Without attenuation the
// factor is 1 and the eye position is not needed.
PointSizer::PointSizer(const Context& ctx)
    : modelview_(ctx.transform.modelview.top()),
      attenuation_(ctx.point.point_distance_attenuation),
      size_(ctx.point.point_size),
      min_(std::max(kMinPointSize, ctx.point.point_size_min)),
      max_(std::min(kMaxPointSize, ctx.point.point_size_max)),
      attenuated_(attenuation_ != glm::vec3(1.0f, 0.0f, 0.0f)) {}

// §3.3: derived = clamp(size · sqrt(1 / (a + b d + c d²))), d the eye's
// distance to the point in eye coordinates. The fade threshold only matters
// with multisampling, which utahgl lacks: then the derived size is the width.
float PointSizer::operator()(const glm::vec4& p) const {
  float derived = size_;
  if (attenuated_) {
    const float d = glm::length(glm::vec3(modelview_ * p));
    const float factor = attenuation_.x + d * (attenuation_.y + d * attenuation_.z);
    derived = factor > 0.0f ? size_ / std::sqrt(factor) : max_;  // NaN too: unbounded
  }
  return std::min(std::max(derived, min_), max_);
}

}  // namespace utahgl::geometry
