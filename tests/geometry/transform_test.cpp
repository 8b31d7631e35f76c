// §2.11: derived matrices, the normal matrix and GL_RESCALE_NORMAL (§2.11.3).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "geometry/derived.h"
#include "geometry/transform.h"
#include "geometry/viewport.h"

namespace utahgl::geometry {
namespace {

constexpr float kTol = 1e-5f;

void expect_vec3(const glm::vec3& a, const glm::vec3& b) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], kTol) << "component " << i;
}

TEST(Derived, ModelviewProjectionAndDirtyBit) {
  Context ctx;
  ctx.transform.modelview.top() = glm::translate(glm::mat4(1.0f), {1, 2, 3});
  ctx.transform.projection.top() = glm::scale(glm::mat4(1.0f), {2, 2, 2});
  ctx.dirty = kDirtyAll;
  update_derived_state(ctx);
  EXPECT_EQ(ctx.dirty, kDirtyAll & ~kDirtyMatrices);  // only its own bit is cleared
  const glm::vec4 p = ctx.derived.modelview_projection * glm::vec4(1, 1, 1, 1);
  EXPECT_EQ(p, glm::vec4(4, 6, 8, 1));

  // Without the bit, nothing is recomputed.
  ctx.transform.modelview.top() = glm::mat4(1.0f);
  update_derived_state(ctx);
  EXPECT_EQ(ctx.derived.modelview_projection * glm::vec4(1, 1, 1, 1), glm::vec4(4, 6, 8, 1));
}

TEST(Derived, NormalMatrixIsInverseTransposeOfUpperLeft3x3) {
  Context ctx;
  // A non-uniform scale: normals scale by the reciprocals.
  ctx.transform.modelview.top() = glm::scale(glm::mat4(1.0f), {2, 4, 8});
  update_derived_state(ctx);
  expect_vec3(ctx.derived.normal_matrix * glm::vec3(1, 1, 1), {0.5f, 0.25f, 0.125f});

  // A shear x += y: a plane y = x has normal (1, -1, 0) and maps to y = x / 2,
  // whose normal is (1, -2, 0).
  glm::mat4 shear(1.0f);
  shear[1][0] = 1.0f;
  ctx.transform.modelview.top() = shear;
  ctx.dirty |= kDirtyMatrices;
  update_derived_state(ctx);
  expect_vec3(ctx.derived.normal_matrix * glm::vec3(1, -1, 0), {1, -2, 0});
}

TEST(Derived, RescaleFactorFromThirdRowOfInverse) {
  Context ctx;
  // M = diag(2, 3, 4): M^-1 = diag(1/2, 1/3, 1/4), third row (0, 0, 1/4), f = 4.
  ctx.transform.modelview.top() = glm::scale(glm::mat4(1.0f), {2, 3, 4});
  update_derived_state(ctx);
  EXPECT_NEAR(ctx.derived.rescale_factor, 4.0f, kTol);

  // Uniform scale 3 after a rotation: f = 3 and rescaled normals are unit again.
  ctx.transform.modelview.top() =
      glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))), {3, 3, 3});
  ctx.dirty |= kDirtyMatrices;
  update_derived_state(ctx);
  EXPECT_NEAR(ctx.derived.rescale_factor, 3.0f, kTol);
  ctx.transform.rescale_normal = true;
  const glm::vec3 in[] = {glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f))};
  std::vector<glm::vec3> out;
  transform_normals(ctx.derived, ctx.transform, in, out);
  EXPECT_NEAR(glm::length(out[0]), 1.0f, kTol);
}

TEST(Transform, NormalizeMakesUnitNormals) {
  Context ctx;
  ctx.transform.modelview.top() = glm::scale(glm::mat4(1.0f), {2, 5, 1});
  update_derived_state(ctx);
  ctx.transform.normalize = true;
  const glm::vec3 in[] = {{1, 1, 0}, {0, 0, 3}};
  std::vector<glm::vec3> out;
  transform_normals(ctx.derived, ctx.transform, in, out);
  expect_vec3(out[0], glm::normalize(glm::vec3(0.5f, 0.2f, 0.0f)));
  expect_vec3(out[1], {0, 0, 1});
}

TEST(Transform, NormalsUnchangedWithoutRescaleOrNormalize) {
  Context ctx;
  ctx.transform.modelview.top() = glm::scale(glm::mat4(1.0f), {2, 2, 2});
  update_derived_state(ctx);
  const glm::vec3 in[] = {{0, 0, 1}};
  std::vector<glm::vec3> out;
  transform_normals(ctx.derived, ctx.transform, in, out);
  expect_vec3(out[0], {0, 0, 0.5f});
}

TEST(Viewport, WindowCoordinatesWithDepthRange) {
  TransformState t;
  t.viewport = {10, 20, 100, 50};
  t.depth_range = {0.2, 0.6};
  const glm::vec4 w = to_window(make_viewport(t), {1.0f, -1.0f, 1.0f, 2.0f});
  // ndc (0.5, -0.5, 0.5): x = 0.5 * 50 + 60, y = -0.5 * 25 + 45, z = 0.5 * 0.2 + 0.4.
  EXPECT_FLOAT_EQ(w.x, 85.0f);
  EXPECT_FLOAT_EQ(w.y, 32.5f);
  EXPECT_FLOAT_EQ(w.z, 0.5f);
  EXPECT_FLOAT_EQ(w.w, 0.5f);
}

}  // namespace
}  // namespace utahgl::geometry
