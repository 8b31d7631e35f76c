// §2.14: light and material parameters as set and queried through the API:
// positions stored in eye coordinates, integer conversions, colour material.
#include <climits>
#include <cmath>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiLighting = GLTest;

std::vector<float> LightParam(GLenum light, GLenum pname, int n) {
  std::vector<float> v(n, -12345.0f);
  glGetLightfv(light, pname, v.data());
  return v;
}

std::vector<float> MaterialParam(GLenum face, GLenum pname, int n) {
  std::vector<float> v(n, -12345.0f);
  glGetMaterialfv(face, pname, v.data());
  return v;
}

::testing::AssertionResult Near(const std::vector<float>& got, std::vector<double> want) {
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(std::abs(got[i] - want[i]) <= 1e-5 * std::max(1.0, std::abs(want[i]))))
      return ::testing::AssertionFailure()
             << "component " << i << " is " << got[i] << ", expected " << want[i];
  }
  return ::testing::AssertionSuccess();
}

// §2.14.2: the position is transformed by the modelview matrix in force when
// glLight is called, and kept in eye coordinates.
TEST_F(ApiLighting, PositionIsStoredInEyeCoordinates) {
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 0, 1);  // by hand: (x, y, z) -> (-y, x, z), then + (1, 2, 3)
  const float local[4] = {1, 0, 0, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, local);
  EXPECT_TRUE(Near(LightParam(GL_LIGHT1, GL_POSITION, 4), {1, 3, 3, 1}));
  const float dir[4] = {0, 2, 0, 0};  // a direction: w = 0, translation does not apply
  glLightfv(GL_LIGHT2, GL_POSITION, dir);
  EXPECT_TRUE(Near(LightParam(GL_LIGHT2, GL_POSITION, 4), {-2, 0, 0, 0}));
  const float homogeneous[4] = {0, 0, 1, 2};
  glLightfv(GL_LIGHT3, GL_POSITION, homogeneous);
  EXPECT_TRUE(Near(LightParam(GL_LIGHT3, GL_POSITION, 4), {2, 4, 7, 2}));
  // A later modelview change does not move the lights already placed.
  glLoadIdentity();
  glTranslatef(10, 10, 10);
  EXPECT_TRUE(Near(LightParam(GL_LIGHT1, GL_POSITION, 4), {1, 3, 3, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.2: the spot direction is transformed by the upper-left 3x3 of the
// modelview (no translation, no normalization).
TEST_F(ApiLighting, SpotDirectionIsStoredInEyeCoordinates) {
  glTranslatef(5, 5, 5);
  glRotatef(90, 0, 0, 1);
  glScalef(2, 2, 2);
  const float d[3] = {1, 0, 0};
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
  EXPECT_TRUE(Near(LightParam(GL_LIGHT0, GL_SPOT_DIRECTION, 3), {0, 2, 0}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.2: the projection matrix plays no part.
TEST_F(ApiLighting, ProjectionDoesNotApplyToLights) {
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  const float p[4] = {1, 2, 3, 1};
  glLightfv(GL_LIGHT4, GL_POSITION, p);
  EXPECT_TRUE(Near(LightParam(GL_LIGHT4, GL_POSITION, 4), {1, 2, 3, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.2: integer position components convert plainly; integer colours map
// [-2^31, 2^31 - 1] onto [-1, 1] (table 2.9); §6.1.2 maps them back.
TEST_F(ApiLighting, IntegerForms) {
  const GLint pos[4] = {3, -4, 5, 1};
  glLightiv(GL_LIGHT5, GL_POSITION, pos);
  EXPECT_EQ(LightParam(GL_LIGHT5, GL_POSITION, 4), (std::vector<float>{3, -4, 5, 1}));
  const GLint color[4] = {INT_MAX, INT_MIN, INT_MAX, INT_MAX};
  glLightiv(GL_LIGHT5, GL_AMBIENT, color);
  const std::vector<float> a = LightParam(GL_LIGHT5, GL_AMBIENT, 4);
  EXPECT_FLOAT_EQ(a[0], 1.0f);
  EXPECT_FLOAT_EQ(a[1], -1.0f);
  GLint back[4] = {0, 0, 0, 0};
  glGetLightiv(GL_LIGHT5, GL_AMBIENT, back);
  EXPECT_EQ(back[0], INT_MAX);
  EXPECT_EQ(back[1], INT_MIN);
  glLighti(GL_LIGHT5, GL_SPOT_CUTOFF, 45);
  EXPECT_EQ(LightParam(GL_LIGHT5, GL_SPOT_CUTOFF, 1), (std::vector<float>{45}));
  GLint pos_back[4] = {0, 0, 0, 0};
  glGetLightiv(GL_LIGHT5, GL_POSITION, pos_back);
  EXPECT_EQ(pos_back[1], -4);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Every scalar and vector parameter is stored and read back as given.
TEST_F(ApiLighting, LightParametersRoundTrip) {
  const float amb[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  const float dif[4] = {0.5f, 0.6f, 0.7f, 0.8f};
  const float spe[4] = {0.9f, 1.0f, 0.0f, 0.5f};
  glLightfv(GL_LIGHT7, GL_AMBIENT, amb);
  glLightfv(GL_LIGHT7, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT7, GL_SPECULAR, spe);
  glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 64.0f);
  glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT7, GL_CONSTANT_ATTENUATION, 2.0f);
  glLightf(GL_LIGHT7, GL_LINEAR_ATTENUATION, 0.5f);
  glLightf(GL_LIGHT7, GL_QUADRATIC_ATTENUATION, 0.25f);
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_AMBIENT, 4), (std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_DIFFUSE, 4), (std::vector<float>{0.5f, 0.6f, 0.7f, 0.8f}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_SPECULAR, 4), (std::vector<float>{0.9f, 1.0f, 0.0f, 0.5f}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_SPOT_EXPONENT, 1), (std::vector<float>{64}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_SPOT_CUTOFF, 1), (std::vector<float>{30}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_CONSTANT_ATTENUATION, 1), (std::vector<float>{2}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_LINEAR_ATTENUATION, 1), (std::vector<float>{0.5f}));
  EXPECT_EQ(LightParam(GL_LIGHT7, GL_QUADRATIC_ATTENUATION, 1), (std::vector<float>{0.25f}));
  // The other lights are untouched.
  EXPECT_EQ(LightParam(GL_LIGHT6, GL_AMBIENT, 4), (std::vector<float>{0, 0, 0, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.2: glLightModel parameters.
TEST_F(ApiLighting, LightModelRoundTrip) {
  const float amb[4] = {0.0f, 0.25f, 0.5f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_EQ(GetFloats(GL_LIGHT_MODEL_AMBIENT, 4), (std::vector<float>{0.0f, 0.25f, 0.5f, 1.0f}));
  EXPECT_EQ(GetInt(GL_LIGHT_MODEL_LOCAL_VIEWER), GL_TRUE);
  EXPECT_EQ(GetInt(GL_LIGHT_MODEL_TWO_SIDE), GL_TRUE);
  EXPECT_EQ(GetInt(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.2: glMaterial with FRONT, BACK or FRONT_AND_BACK sets those faces only.
TEST_F(ApiLighting, MaterialFaces) {
  const float red[4] = {1, 0, 0, 1};
  const float blue[4] = {0, 0, 1, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_BACK, GL_DIFFUSE, blue);
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_DIFFUSE, 4), (std::vector<float>{1, 0, 0, 1}));
  EXPECT_EQ(MaterialParam(GL_BACK, GL_DIFFUSE, 4), (std::vector<float>{0, 0, 1, 1}));
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    EXPECT_EQ(MaterialParam(face, GL_AMBIENT, 4), (std::vector<float>{1, 0, 0, 1}));
    EXPECT_EQ(MaterialParam(face, GL_DIFFUSE, 4), (std::vector<float>{1, 0, 0, 1}));
  }
  glMaterialf(GL_BACK, GL_SHININESS, 100.0f);
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_SHININESS, 1), (std::vector<float>{0}));
  EXPECT_EQ(MaterialParam(GL_BACK, GL_SHININESS, 1), (std::vector<float>{100}));
  const float em[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  glMaterialfv(GL_FRONT, GL_EMISSION, em);
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_EMISSION, 4), (std::vector<float>{0.25f, 0.5f, 0.75f, 1}));
  EXPECT_EQ(MaterialParam(GL_BACK, GL_EMISSION, 4), (std::vector<float>{0, 0, 0, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.3: with COLOR_MATERIAL enabled the tracked parameters follow the
// current colour; glMaterial does not change a tracked parameter.
TEST_F(ApiLighting, ColorMaterialTracksTheCurrentColor) {
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  // Disabled: no tracking.
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_DIFFUSE, 4), (std::vector<float>{0.8f, 0.8f, 0.8f, 1}));
  glEnable(GL_COLOR_MATERIAL);  // default: FRONT_AND_BACK, AMBIENT_AND_DIFFUSE
  // Tracking is in force at once, "at all times" while enabled.
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    EXPECT_EQ(MaterialParam(face, GL_AMBIENT, 4), (std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(MaterialParam(face, GL_DIFFUSE, 4), (std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(MaterialParam(face, GL_SPECULAR, 4), (std::vector<float>{0, 0, 0, 1}));
  }
  glColor3f(0.5f, 0.6f, 0.7f);
  EXPECT_EQ(MaterialParam(GL_BACK, GL_DIFFUSE, 4), (std::vector<float>{0.5f, 0.6f, 0.7f, 1}));

  const float green[4] = {0, 1, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, green);   // tracked: no change
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, green);  // not tracked: changes
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_DIFFUSE, 4), (std::vector<float>{0.5f, 0.6f, 0.7f, 1}));
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_SPECULAR, 4), (std::vector<float>{0, 1, 0, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.3: ColorMaterial picks the face and parameter; the others are free.
TEST_F(ApiLighting, ColorMaterialFaceAndParameter) {
  glColorMaterial(GL_FRONT, GL_EMISSION);
  glEnable(GL_COLOR_MATERIAL);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_EMISSION, 4), (std::vector<float>{0.25f, 0.5f, 0.75f, 1}));
  EXPECT_EQ(MaterialParam(GL_BACK, GL_EMISSION, 4), (std::vector<float>{0, 0, 0, 1}));
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_AMBIENT, 4), (std::vector<float>{0.2f, 0.2f, 0.2f, 1}));
  const float red[4] = {1, 0, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, red);  // back is not tracked
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_EMISSION, 4), (std::vector<float>{0.25f, 0.5f, 0.75f, 1}));
  EXPECT_EQ(MaterialParam(GL_BACK, GL_EMISSION, 4), (std::vector<float>{1, 0, 0, 1}));

  glColorMaterial(GL_BACK, GL_SPECULAR);
  glColor4f(0.0f, 0.125f, 0.0f, 1.0f);
  EXPECT_EQ(MaterialParam(GL_BACK, GL_SPECULAR, 4), (std::vector<float>{0, 0.125f, 0, 1}));
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_SPECULAR, 4), (std::vector<float>{0, 0, 0, 1}));
  // The front emission keeps the last colour it tracked.
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_EMISSION, 4), (std::vector<float>{0.25f, 0.5f, 0.75f, 1}));

  glDisable(GL_COLOR_MATERIAL);
  glColor4f(1, 1, 1, 1);
  EXPECT_EQ(MaterialParam(GL_BACK, GL_SPECULAR, 4), (std::vector<float>{0, 0.125f, 0, 1}));
  EXPECT_EQ(GetInt(GL_COLOR_MATERIAL_FACE), GL_BACK);
  EXPECT_EQ(GetInt(GL_COLOR_MATERIAL_PARAMETER), GL_SPECULAR);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.3: glColor inside Begin/End updates the tracked material too.
TEST_F(ApiLighting, ColorMaterialInsideBeginEnd) {
  glEnable(GL_COLOR_MATERIAL);
  glBegin(GL_POINTS);
  glColor3f(0.0f, 0.5f, 1.0f);
  glEnd();
  EXPECT_EQ(MaterialParam(GL_FRONT, GL_DIFFUSE, 4), (std::vector<float>{0, 0.5f, 1, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.14.1: enabling lighting and lights is state the queries see.
TEST_F(ApiLighting, EnableLights) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT3);
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_LIGHT2), GL_FALSE);
  glDisable(GL_LIGHT3);
  EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_FALSE);
  glShadeModel(GL_FLAT);
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_FLAT);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test
