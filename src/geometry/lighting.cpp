#include "geometry/lighting.h"

#include <algorithm>
#include <cmath>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <numbers>

#include "geometry/color.h"
#include "state/color_material.h"

namespace utahgl::geometry {
namespace {

PreparedLight prepare_light(const Light& light) {
  PreparedLight p;
  p.ambient = glm::vec3(light.ambient);
  p.diffuse = glm::vec3(light.diffuse);
  p.specular = glm::vec3(light.specular);
  // §2.14.1: a light with w = 0 is a direction; VP_pli is then constant.
  p.positional = light.position.w != 0.0f;
  p.position = p.positional ? glm::vec3(light.position) / light.position.w
                            : glm::normalize(glm::vec3(light.position));
  p.spot = light.spot_cutoff != 180.0f;
  p.spot_direction = glm::normalize(light.spot_direction);
  p.spot_exponent = light.spot_exponent;
  p.spot_cos_cutoff =
      static_cast<float>(std::cos(double{light.spot_cutoff} * std::numbers::pi / 180.0));
  p.attenuation = {light.constant_attenuation, light.linear_attenuation,
                   light.quadratic_attenuation};
  return p;
}

// §2.14.1 spot_i, with `d` the unit vector from the light to the vertex.
float spot_factor(const PreparedLight& light, const glm::vec3& d) {
  const float cos_angle = glm::dot(d, light.spot_direction);
  if (!(cos_angle >= light.spot_cos_cutoff)) return 0.0f;
  return std::pow(std::max(0.0f, cos_angle), light.spot_exponent);
}

// §2.14.1 att_i for a positional light at distance `d`.
float attenuation(const PreparedLight& light, float d) {
  const glm::vec3& k = light.attenuation;
  return 1.0f / (k[0] + k[1] * d + k[2] * d * d);
}

void light_face(const LightingState& lighting, const LightSetup& setup, Face face,
                std::span<const glm::vec4> eye, std::span<const glm::vec3> normal,
                std::span<const glm::vec4> color, const MaterialTrack& materials, FaceColors& out) {
  const size_t n = normal.size();
  out.primary.resize(n);
  if (setup.separate_specular) out.secondary.resize(n);
  // §2.14.3: the vertex colour replaces the tracked parameters of the tracked faces.
  const bool tracked =
      lighting.color_material && color_material_tracks_face(lighting.color_material_face, face);
  // §2.14.1: the back face is lit with its own material and the normal negated.
  const float sign = face == kFront ? 1.0f : -1.0f;
  Material material = materials.begin[face];
  size_t change = 0;
  for (size_t i = 0; i < n; ++i) {
    for (; change < materials.changes.size() && materials.changes[change].first_vertex <= i;
         ++change)
      material = materials.changes[change].materials[face];
    if (tracked) track_color(lighting.color_material_parameter, material, color[i]);
    const glm::vec3 v = setup.needs_eye ? glm::vec3(eye[i]) / eye[i].w : glm::vec3(0.0f);
    const LitColor c = light_vertex(setup, material, v, sign * normal[i]);
    // §2.14.6: colours are clamped to [0, 1] after lighting.
    out.primary[i] = clamp01(c.primary);
    if (setup.separate_specular) out.secondary[i] = clamp01(c.secondary);
  }
}

}  // namespace

LightSetup prepare_lights(const LightingState& lighting) {
  LightSetup s;
  for (const Light& light : lighting.light) {
    if (!light.enabled) continue;
    s.lights[s.count] = prepare_light(light);
    s.needs_eye = s.needs_eye || s.lights[s.count].positional;
    ++s.count;
  }
  s.scene_ambient = glm::vec3(lighting.light_model_ambient);
  s.local_viewer = lighting.light_model_local_viewer;
  s.needs_eye = s.needs_eye || s.local_viewer;
  s.separate_specular = lighting.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR;
  return s;
}

LitColor light_vertex(const LightSetup& setup, const Material& material, const glm::vec3& eye,
                      const glm::vec3& normal) {
  const glm::vec3 a_cm(material.ambient), d_cm(material.diffuse), s_cm(material.specular);
  // §2.14.1: e_cm + a_cm * a_cs, then one term per enabled light.
  glm::vec3 primary = glm::vec3(material.emission) + a_cm * setup.scene_ambient;
  glm::vec3 specular(0.0f);
  // VP_e, towards the eye: (0, 0, 1) for an infinite viewer.
  const glm::vec3 to_eye = setup.local_viewer ? glm::normalize(-eye) : glm::vec3(0, 0, 1);
  for (int i = 0; i < setup.count; ++i) {
    const PreparedLight& light = setup.lights[i];
    glm::vec3 vp = light.position;
    float factor = 1.0f;  // att_i * spot_i
    if (light.positional) {
      vp -= eye;
      const float inv_d = glm::inversesqrt(glm::dot(vp, vp));
      vp *= inv_d;
      factor = attenuation(light, 1.0f / inv_d);
    }
    if (light.spot) factor *= spot_factor(light, -vp);
    const float n_dot_vp = glm::dot(normal, vp);
    primary += factor * (a_cm * light.ambient + std::max(0.0f, n_dot_vp) * (d_cm * light.diffuse));
    // f_i: no highlight on a surface facing away from the light.
    if (n_dot_vp > 0.0f) {
      const glm::vec3 h = glm::normalize(vp + to_eye);
      const float n_dot_h = std::max(0.0f, glm::dot(normal, h));
      specular += factor * std::pow(n_dot_h, material.shininess) * (s_cm * light.specular);
    }
  }
  // §2.14.1: the alpha of a lit colour is that of the diffuse material.
  if (setup.separate_specular)
    return {glm::vec4(primary, material.diffuse.a), glm::vec4(specular, 0.0f)};
  return {glm::vec4(primary + specular, material.diffuse.a), glm::vec4(0.0f)};
}

void light_vertices(const LightingState& lighting, const LightSetup& setup, bool two_sided,
                    std::span<const glm::vec4> eye, std::span<const glm::vec3> normal,
                    std::span<const glm::vec4> color, const MaterialTrack& materials,
                    std::array<FaceColors, 2>& out) {
  light_face(lighting, setup, kFront, eye, normal, color, materials, out[kFront]);
  if (two_sided) light_face(lighting, setup, kBack, eye, normal, color, materials, out[kBack]);
}

}  // namespace utahgl::geometry
