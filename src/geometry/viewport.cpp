#include "geometry/viewport.h"

#include "geometry/color.h"

namespace utahgl::geometry {

Viewport make_viewport(const TransformState& transform) {
  const auto [x, y, width, height] = transform.viewport;
  const auto [n, f] = transform.depth_range;
  // §2.11.1: x_w = (p_x / 2) x_d + o_x with o_x = x + p_x / 2; z_w = ((f - n) z_d + n + f) / 2.
  const glm::vec3 half(width / 2.0f, height / 2.0f, static_cast<float>((f - n) / 2.0));
  return {half, {x + half.x, y + half.y, static_cast<float>((n + f) / 2.0)}};
}

// Multiplied in Mesa's order, (x_c * (1 / w_c)) * scale + translate, so that
// vertices snap to the same sub-pixel positions as the reference.
glm::vec4 to_window(const Viewport& viewport, const glm::vec4& clip) {
  const float inv_w = 1.0f / clip.w;
  const glm::vec3 w = glm::vec3(clip) * inv_w * viewport.scale + viewport.translate;
  return {w.x, w.y, clamp01(w.z), inv_w};
}

void to_window(const Viewport& viewport, std::span<const glm::vec4> clip,
               std::vector<glm::vec4>& out) {
  out.resize(clip.size());
  for (size_t i = 0; i < clip.size(); ++i) out[i] = to_window(viewport, clip[i]);
}

}  // namespace utahgl::geometry
