// §2.14: the lighting equation, float32 as Mesa evaluates it.
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "geometry/workspace.h"
#include "state/context.h"

namespace utahgl::geometry {

// One enabled light of table 6.11 in the form the equation uses it.
struct PreparedLight {
  glm::vec3 ambient{0.0f};  // a_cli, d_cli, s_cli (alpha plays no part)
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  glm::vec3 position{0.0f};  // positional: P_pli / w; directional: the unit vector VP_pli
  glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};  // unit s_dli
  float spot_exponent = 0.0f;                   // s_rli
  float spot_cos_cutoff = -1.0f;                // cos(c_rli)
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};      // k_0i, k_1i, k_2i
  bool positional = false;
  bool spot = false;  // c_rli != 180
};

// Everything per-vertex lighting reads, prepared once per draw.
struct LightSetup {
  std::array<PreparedLight, kMaxLights> lights{};
  int count = 0;
  glm::vec3 scene_ambient{0.0f};  // a_cs
  bool local_viewer = false;
  bool separate_specular = false;
  bool needs_eye = false;  // some term depends on the vertex position
};

// §2.14.1: c_pri and c_sec before clamping (§2.14.6); secondary alpha is 0.
struct LitColor {
  glm::vec4 primary{0.0f};
  glm::vec4 secondary{0.0f};
};

LightSetup prepare_lights(const LightingState& lighting);

// §2.14.1 for one vertex at `eye` (eye coordinates, already divided by w) with
// unit normal `normal` facing the side being lit.
LitColor light_vertex(const LightSetup& setup, const Material& material, const glm::vec3& eye,
                      const glm::vec3& normal);

// The materials each vertex is lit with: `begin` from the first vertex,
// then each change from its first vertex on (Material between Begin and End).
struct MaterialTrack {
  const Materials& begin;
  std::span<const MaterialChange> changes;
};

// Lights every vertex for the front face (and the back one when `two_sided`),
// with COLOR_MATERIAL applied per vertex; the colours come out clamped.
// `eye` may be empty when !setup.needs_eye.
void light_vertices(const LightingState& lighting, const LightSetup& setup, bool two_sided,
                    std::span<const glm::vec4> eye, std::span<const glm::vec3> normal,
                    std::span<const glm::vec4> color, const MaterialTrack& materials,
                    std::array<FaceColors, 2>& out);

}  // namespace utahgl::geometry
