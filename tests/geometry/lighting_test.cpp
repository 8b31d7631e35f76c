// §2.14.1 lighting equation against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "geometry/lighting.h"

namespace utahgl::geometry {
namespace {

constexpr float kTol = 1e-5f;

void expect_rgba(const glm::vec4& actual, const glm::vec4& expected) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], kTol) << "component " << i;
}

// One light, no scene ambient and a black material: each test turns on the
// terms it checks.
LightingState one_light(const glm::vec4& position) {
  LightingState s;
  s.lighting = true;
  s.light_model_ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  s.light[0].enabled = true;
  s.light[0].position = position;
  s.light[0].diffuse = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  s.light[0].specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  for (Material& m : s.material) {
    m.ambient = m.diffuse = m.specular = m.emission = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  }
  return s;
}

LitColor light(const LightingState& s, const glm::vec3& eye, const glm::vec3& normal,
               Face face = kFront) {
  return light_vertex(prepare_lights(s), s.material[face], eye, normal);
}

TEST(Lighting, EmissionAndAmbientOnly) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light_model_ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  s.light[0].ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  s.material[kFront].ambient = {0.2f, 0.3f, 0.4f, 1.0f};
  s.material[kFront].emission = {0.05f, 0.0f, 0.0f, 1.0f};
  s.material[kFront].diffuse = {0.0f, 0.0f, 0.0f, 0.7f};
  // e + a_cm * a_cs + a_cm * a_cl; alpha from the diffuse material.
  const LitColor c = light(s, {0, 0, -1}, {0, 0, 1});
  expect_rgba(c.primary, {0.05f + 0.02f + 0.1f, 0.03f + 0.15f, 0.04f + 0.2f, 0.7f});
  expect_rgba(c.secondary, {0, 0, 0, 0});
}

TEST(Lighting, DisabledLightsContributeNothing) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light[0].enabled = false;
  s.light[0].ambient = glm::vec4(1.0f);
  s.material[kFront].ambient = glm::vec4(1.0f);
  expect_rgba(light(s, {0, 0, -1}, {0, 0, 1}).primary, {0, 0, 0, 1});
}

TEST(Lighting, DiffuseAtSixtyDegrees) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.material[kFront].diffuse = {0.8f, 0.6f, 0.4f, 1.0f};
  const float a = std::numbers::pi_v<float> / 3.0f;
  // n . VP = cos 60 = 0.5.
  const LitColor c = light(s, {0, 0, -1}, {std::sin(a), 0.0f, std::cos(a)});
  expect_rgba(c.primary, {0.4f, 0.3f, 0.2f, 1.0f});
}

TEST(Lighting, DiffuseClampedToZeroFacingAway) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.material[kFront].diffuse = glm::vec4(1.0f);
  expect_rgba(light(s, {0, 0, -1}, {0, 0, -1}).primary, {0, 0, 0, 1});
}

TEST(Lighting, DirectionalLightPositionIsNormalized) {
  LightingState s = one_light({0, 0, 7, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.material[kFront].diffuse = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  expect_rgba(light(s, {0, 0, -1}, {0, 0, 1}).primary, {0.5f, 0.5f, 0.5f, 1.0f});
}

TEST(Lighting, SpecularInfiniteViewer) {
  // VP at 45 degrees from the normal; h = VP + (0, 0, 1) bisects it: 22.5 degrees.
  LightingState s = one_light({0, 1, 1, 0});
  s.light[0].specular = glm::vec4(1.0f);
  s.material[kFront].specular = {0.5f, 0.5f, 0.5f, 1.0f};
  s.material[kFront].shininess = 10.0f;
  const float expected = 0.5f * std::pow(std::cos(std::numbers::pi_v<float> / 8.0f), 10.0f);
  const LitColor c = light(s, {3, -2, -5}, {0, 0, 1});  // the position does not matter
  expect_rgba(c.primary, {expected, expected, expected, 1.0f});
}

TEST(Lighting, SpecularLocalViewer) {
  // Vertex at (1, 0, -1): the eye is at 45 degrees from the normal, the light
  // straight above it along the normal.
  LightingState s = one_light({1, 0, 0, 1});
  s.light[0].specular = glm::vec4(1.0f);
  s.material[kFront].specular = glm::vec4(1.0f);
  s.material[kFront].shininess = 4.0f;
  const glm::vec3 eye(1, 0, -1), n(0, 0, 1);

  s.light_model_local_viewer = true;
  const float local = std::pow(std::cos(std::numbers::pi_v<float> / 8.0f), 4.0f);
  expect_rgba(light(s, eye, n).primary, {local, local, local, 1.0f});

  // An infinite viewer looks along (0, 0, 1): h = n, full highlight.
  s.light_model_local_viewer = false;
  expect_rgba(light(s, eye, n).primary, {1, 1, 1, 1});
}

TEST(Lighting, NoSpecularWhenTheLightIsBehindTheSurface) {
  LightingState s = one_light({0, 0, -1, 0});
  s.light[0].specular = glm::vec4(1.0f);
  s.material[kFront].specular = glm::vec4(1.0f);
  s.material[kFront].shininess = 0.0f;  // (n . h)^0 would be 1 without f_i
  expect_rgba(light(s, {0, 0, -1}, {0, 0, 1}).primary, {0, 0, 0, 1});
}

TEST(Lighting, AttenuationOfPositionalLight) {
  LightingState s = one_light({0, 0, 3, 1});
  s.light[0].ambient = {0.2f, 0.2f, 0.2f, 1.0f};
  s.light[0].diffuse = glm::vec4(1.0f);
  s.light[0].constant_attenuation = 1.0f;
  s.light[0].linear_attenuation = 0.5f;
  s.light[0].quadratic_attenuation = 0.25f;
  s.material[kFront].ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  s.material[kFront].diffuse = glm::vec4(1.0f);
  // d = 3: att = 1 / (1 + 0.5 * 3 + 0.25 * 9); it scales ambient and diffuse.
  const float expected = (0.1f + 1.0f) / 4.75f;
  expect_rgba(light(s, {0, 0, 0}, {0, 0, 1}).primary, {expected, expected, expected, 1.0f});
}

TEST(Lighting, HomogeneousLightPositionIsDividedByW) {
  LightingState s = one_light({0, 0, 6, 2});  // the point (0, 0, 3)
  s.light[0].diffuse = glm::vec4(1.0f);
  s.light[0].quadratic_attenuation = 1.0f;
  s.material[kFront].diffuse = glm::vec4(1.0f);
  const float expected = 1.0f / 10.0f;  // 1 / (1 + 9)
  expect_rgba(light(s, {0, 0, 0}, {0, 0, 1}).primary, {expected, expected, expected, 1.0f});
}

TEST(Lighting, NoAttenuationForDirectionalLight) {
  LightingState s = one_light({0, 0, 3, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.light[0].linear_attenuation = 5.0f;
  s.material[kFront].diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  expect_rgba(light(s, {0, 0, 0}, {0, 0, 1}).primary, {0.5f, 0.5f, 0.5f, 1.0f});
}

// A spotlight at the origin pointing down -z; the vertex at `angle` off its axis
// at distance 1, its normal facing the light.
LitColor spot(float cutoff, float exponent, float angle, const glm::vec3& direction) {
  LightingState s = one_light({0, 0, 0, 1});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.light[0].spot_direction = direction;
  s.light[0].spot_cutoff = cutoff;
  s.light[0].spot_exponent = exponent;
  s.material[kFront].diffuse = glm::vec4(1.0f);
  const glm::vec3 v(std::sin(angle), 0.0f, -std::cos(angle));
  return light(s, v, -v);
}

float degrees(float d) { return d * std::numbers::pi_v<float> / 180.0f; }

TEST(Lighting, SpotInsideCone) {
  const float expected = std::pow(std::cos(degrees(20.0f)), 2.0f);
  expect_rgba(spot(30.0f, 2.0f, degrees(20.0f), {0, 0, -1}).primary,
              {expected, expected, expected, 1.0f});
}

TEST(Lighting, SpotDirectionIsNormalized) {
  const float expected = std::pow(std::cos(degrees(20.0f)), 2.0f);
  expect_rgba(spot(30.0f, 2.0f, degrees(20.0f), {0, 0, -5}).primary,
              {expected, expected, expected, 1.0f});
}

TEST(Lighting, SpotOutsideCone) {
  expect_rgba(spot(30.0f, 2.0f, degrees(40.0f), {0, 0, -1}).primary, {0, 0, 0, 1});
}

TEST(Lighting, SpotCutoff180IsNoSpot) {
  expect_rgba(spot(180.0f, 50.0f, degrees(80.0f), {0, 0, -1}).primary, {1, 1, 1, 1});
}

TEST(Lighting, TwoSidedBackUsesBackMaterialAndNegatedNormal) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light_model_two_side = true;
  s.light[0].diffuse = glm::vec4(1.0f);
  s.material[kFront].diffuse = {1.0f, 0.0f, 0.0f, 0.25f};
  s.material[kBack].diffuse = {0.0f, 0.5f, 0.0f, 0.75f};
  const glm::vec4 eye(0, 0, -1, 1);
  const glm::vec3 normal(0, 0, -1);  // the front faces away from the light
  const glm::vec4 color(1.0f);
  std::array<FaceColors, 2> out;
  light_vertices(s, prepare_lights(s), true, {&eye, 1}, {&normal, 1}, {&color, 1}, {s.material, {}},
                 out);
  expect_rgba(out[kFront].primary[0], {0, 0, 0, 0.25f});
  expect_rgba(out[kBack].primary[0], {0, 0.5f, 0, 0.75f});
}

TEST(Lighting, ColorMaterialReplacesTrackedParameterOfTrackedFace) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.color_material = true;
  s.color_material_face = GL_FRONT;
  s.color_material_parameter = GL_DIFFUSE;
  s.material[kFront].diffuse = glm::vec4(1.0f);
  s.material[kBack].diffuse = {0.1f, 0.1f, 0.1f, 1.0f};
  const glm::vec4 eye[2] = {{0, 0, -1, 1}, {0, 0, -1, 1}};
  const glm::vec3 normal[2] = {{0, 0, 1}, {0, 0, -1}};
  const glm::vec4 color[2] = {{0.2f, 0.4f, 0.6f, 0.5f}, {0.8f, 0.6f, 0.4f, 0.3f}};
  std::array<FaceColors, 2> out;
  light_vertices(s, prepare_lights(s), true, eye, normal, color, {s.material, {}}, out);
  // Per vertex, the colour is the front diffuse (alpha included).
  expect_rgba(out[kFront].primary[0], color[0]);
  expect_rgba(out[kFront].primary[1], {0, 0, 0, 0.3f});
  // The back is not tracked: vertex 1's back faces the light with its own diffuse.
  expect_rgba(out[kBack].primary[1], {0.1f, 0.1f, 0.1f, 1.0f});
}

TEST(Lighting, ColorMaterialAmbientAndDiffuse) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light_model_ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  s.light[0].diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  s.color_material = true;  // defaults: FRONT_AND_BACK, AMBIENT_AND_DIFFUSE
  const glm::vec4 eye(0, 0, -1, 1);
  const glm::vec3 normal(0, 0, 1);
  const glm::vec4 color(0.4f, 0.2f, 0.8f, 0.6f);
  std::array<FaceColors, 2> out;
  light_vertices(s, prepare_lights(s), false, {&eye, 1}, {&normal, 1}, {&color, 1},
                 {s.material, {}}, out);
  // a_cm * a_cs + d_cm * d_cl = c * 0.5 + c * 0.5.
  expect_rgba(out[kFront].primary[0], color);
}

TEST(Lighting, SeparateSpecularGoesToSecondary) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.light[0].specular = glm::vec4(1.0f);
  s.material[kFront].diffuse = {0.25f, 0.25f, 0.25f, 0.5f};
  s.material[kFront].specular = {0.5f, 0.5f, 0.5f, 1.0f};
  s.material[kFront].shininess = 20.0f;
  // n = h: full highlight.
  const LitColor single = light(s, {0, 0, -1}, {0, 0, 1});
  expect_rgba(single.primary, {0.75f, 0.75f, 0.75f, 0.5f});
  expect_rgba(single.secondary, {0, 0, 0, 0});

  s.light_model_color_control = GL_SEPARATE_SPECULAR_COLOR;
  const LitColor separate = light(s, {0, 0, -1}, {0, 0, 1});
  expect_rgba(separate.primary, {0.25f, 0.25f, 0.25f, 0.5f});
  expect_rgba(separate.secondary, {0.5f, 0.5f, 0.5f, 0.0f});
}

TEST(Lighting, SumOfLightsAndClamping) {
  LightingState s = one_light({0, 0, 1, 0});
  s.light[0].diffuse = glm::vec4(1.0f);
  s.light[1].enabled = true;
  s.light[1].diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  s.light[1].position = {0, 0, 1, 0};
  s.material[kFront].diffuse = {0.6f, 0.2f, 0.4f, 1.0f};
  // Unclamped from the equation: 1.5 * diffuse; clamped per vertex by light_vertices.
  expect_rgba(light(s, {0, 0, -1}, {0, 0, 1}).primary, {0.9f, 0.3f, 0.6f, 1.0f});
  s.material[kFront].diffuse = {0.8f, 0.2f, 0.4f, 2.0f};
  const glm::vec4 eye(0, 0, -1, 1);
  const glm::vec3 normal(0, 0, 1);
  const glm::vec4 color(1.0f);
  std::array<FaceColors, 2> out;
  light_vertices(s, prepare_lights(s), false, {&eye, 1}, {&normal, 1}, {&color, 1},
                 {s.material, {}}, out);
  expect_rgba(out[kFront].primary[0], {1.0f, 0.3f, 0.6f, 1.0f});
}

}  // namespace
}  // namespace utahgl::geometry
