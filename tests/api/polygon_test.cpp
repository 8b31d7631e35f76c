// Client clip planes (§2.12), polygon modes, offset and stipple (§3.5.4-§3.5.6):
// their errors, state, display lists, attribute groups and pixels, through the
// public API.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

constexpr int kW = 16, kH = 16;

class Polygon : public GLTest {
 protected:
  Polygon() : GLTest({.width = kW, .height = kH}) {}
  void SetUp() override {
    GLTest::SetUp();
    glClear(GL_COLOR_BUFFER_BIT);  // zeros, not the canary
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kW, 0, kH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }

  bool Lit(int x, int y) const { return buffer_[(y * kW + x) * 4] != 0; }
  int LitCount() const {
    int n = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) n += Lit(x, y);
    return n;
  }
  static std::array<double, 4> ClipPlane(GLenum p) {
    std::array<double, 4> e;
    e.fill(-7.0);
    glGetClipPlane(p, e.data());
    return e;
  }
};

void FullQuad() {
  glColor3f(1, 1, 1);
  glRectf(0, 0, kW, kH);
}

TEST_F(Polygon, ClipPlaneIsTransformedByTheInverseModelview) {
  // Under a translation by (2, 0, 0) and a scale of 2 in x, the object plane
  // x >= 1 is the eye plane x_e >= 4: (1, 0, 0, -1) M^-1 = (0.5, 0, 0, -2).
  glTranslatef(2, 0, 0);
  glScalef(2, 1, 1);
  const GLdouble eq[4] = {1, 0, 0, -1};
  glClipPlane(GL_CLIP_PLANE3, eq);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  const auto e = ClipPlane(GL_CLIP_PLANE3);
  EXPECT_DOUBLE_EQ(e[0], 0.5);
  EXPECT_DOUBLE_EQ(e[1], 0.0);
  EXPECT_DOUBLE_EQ(e[2], 0.0);
  EXPECT_DOUBLE_EQ(e[3], -2.0);
  // Changing the matrix afterwards leaves the eye-space plane alone.
  glLoadIdentity();
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE3), e);
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE0), (std::array<double, 4>{0, 0, 0, 0}));
}

TEST_F(Polygon, ClipPlaneErrors) {
  const GLdouble eq[4] = {1, 2, 3, 4};
  const Snapshot before = TakeSnapshot();
  glClipPlane(GL_CLIP_PLANE0 + 6, eq);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glClipPlane(GL_CLIP_PLANE0 - 1, eq);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  std::array<double, 4> e{9, 9, 9, 9};
  glGetClipPlane(GL_LIGHT0, e.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(e, (std::array<double, 4>{9, 9, 9, 9}));
  glEnable(GL_CLIP_PLANE0 + 6);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBegin(GL_TRIANGLES);
  glClipPlane(GL_CLIP_PLANE0, eq);
  glGetClipPlane(GL_CLIP_PLANE0, e.data());
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE0), (std::array<double, 4>{0, 0, 0, 0}));
  EXPECT_TRUE(TakeSnapshot() == before);
}

TEST_F(Polygon, ClipPlanesClipTrianglesPointsAndTheRasterPosition) {
  const GLdouble keep_left[4] = {-1, 0, 0, 8};  // x <= 8
  glClipPlane(GL_CLIP_PLANE5, keep_left);
  glEnable(GL_CLIP_PLANE5);
  EXPECT_TRUE(glIsEnabled(GL_CLIP_PLANE5));
  FullQuad();
  EXPECT_EQ(LitCount(), 8 * kH);
  EXPECT_TRUE(Lit(7, 3));
  EXPECT_FALSE(Lit(8, 3));
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  glVertex2f(4.5f, 4.5f);
  glVertex2f(12.5f, 4.5f);
  glEnd();
  EXPECT_EQ(LitCount(), 1);
  EXPECT_TRUE(Lit(4, 4));
  glRasterPos2f(12.5f, 4.5f);
  EXPECT_EQ(GetInt(GL_CURRENT_RASTER_POSITION_VALID), GL_FALSE);
  glRasterPos2f(4.5f, 4.5f);
  EXPECT_EQ(GetInt(GL_CURRENT_RASTER_POSITION_VALID), GL_TRUE);
  glDisable(GL_CLIP_PLANE5);
  glRasterPos2f(12.5f, 4.5f);
  EXPECT_EQ(GetInt(GL_CURRENT_RASTER_POSITION_VALID), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(Polygon, ClipPlanesAreTransformStateAndEnables) {
  const GLdouble a[4] = {1, 0, 0, 0}, b[4] = {0, 1, 0, 0};
  glClipPlane(GL_CLIP_PLANE1, a);
  glPushAttrib(GL_TRANSFORM_BIT);
  glClipPlane(GL_CLIP_PLANE1, b);
  glEnable(GL_CLIP_PLANE1);
  glPopAttrib();
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE1), (std::array<double, 4>{1, 0, 0, 0}));
  EXPECT_FALSE(glIsEnabled(GL_CLIP_PLANE1));
  glPushAttrib(GL_ENABLE_BIT);
  glClipPlane(GL_CLIP_PLANE1, b);
  glEnable(GL_CLIP_PLANE1);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_CLIP_PLANE1));
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE1), (std::array<double, 4>{0, 1, 0, 0}));
  EXPECT_EQ(GetInt(GL_MAX_CLIP_PLANES), 6);
}

TEST_F(Polygon, CompiledClipPlaneTakesTheModelviewOfItsExecution) {
  const GLdouble eq[4] = {1, 0, 0, 0};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glClipPlane(GL_CLIP_PLANE2, eq);
  glEndList();
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE2), (std::array<double, 4>{0, 0, 0, 0}));
  glTranslatef(3, 0, 0);
  glCallList(list);
  EXPECT_EQ(ClipPlane(GL_CLIP_PLANE2), (std::array<double, 4>{1, 0, 0, -3}));
}

TEST_F(Polygon, PolygonModeStateAndErrors) {
  EXPECT_EQ(GetInts(GL_POLYGON_MODE, 2), (std::vector<GLint>{GL_FILL, GL_FILL}));
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  EXPECT_EQ(GetInts(GL_POLYGON_MODE, 2), (std::vector<GLint>{GL_LINE, GL_POINT}));
  const Snapshot before = TakeSnapshot();
  glPolygonMode(GL_LEFT, GL_FILL);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glPolygonMode(GL_FRONT, GL_TRIANGLES);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBegin(GL_POINTS);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonOffset(1, 1);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_TRUE(TakeSnapshot() == before);
  EXPECT_EQ(GetInts(GL_POLYGON_MODE, 2), (std::vector<GLint>{GL_LINE, GL_POINT}));
  glPushAttrib(GL_POLYGON_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPolygonOffset(2.5f, -3.0f);
  glEnable(GL_POLYGON_OFFSET_LINE);
  EXPECT_EQ(GetFloats(GL_POLYGON_OFFSET_FACTOR, 1)[0], 2.5f);
  EXPECT_EQ(GetFloats(GL_POLYGON_OFFSET_UNITS, 1)[0], -3.0f);
  glPopAttrib();
  EXPECT_EQ(GetInts(GL_POLYGON_MODE, 2), (std::vector<GLint>{GL_LINE, GL_POINT}));
  EXPECT_EQ(GetFloats(GL_POLYGON_OFFSET_FACTOR, 1)[0], 0.0f);
  EXPECT_FALSE(glIsEnabled(GL_POLYGON_OFFSET_LINE));
}

TEST_F(Polygon, LineModeDrawsOnlyFlaggedEdges) {
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  glEdgeFlag(GL_FALSE);  // the bottom edge (1.5,1.5)-(13.5,1.5) is hidden
  glVertex2f(1.5f, 1.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(13.5f, 1.5f);
  glVertex2f(1.5f, 13.5f);
  glEnd();
  EXPECT_FALSE(Lit(7, 1));
  EXPECT_TRUE(Lit(1, 7));   // the left edge
  EXPECT_TRUE(Lit(7, 7));   // the diagonal
  EXPECT_FALSE(Lit(4, 4));  // not filled
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glBegin(GL_TRIANGLES);
  glEdgeFlag(GL_FALSE);
  glVertex2f(1.5f, 1.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(13.5f, 1.5f);
  glVertex2f(1.5f, 13.5f);
  glEnd();
  EXPECT_EQ(LitCount(), 2);
  EXPECT_TRUE(Lit(13, 1));
  EXPECT_TRUE(Lit(1, 13));
}

TEST_F(Polygon, BackFacesTakeTheBackMode) {
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_POINT);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);  // clockwise: a back face
  glVertex2f(2.5f, 2.5f);
  glVertex2f(2.5f, 12.5f);
  glVertex2f(12.5f, 12.5f);
  glVertex2f(12.5f, 2.5f);
  glEnd();
  EXPECT_EQ(LitCount(), 4);
}

TEST_F(Polygon, OffsetPullsAFillInFront) {
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  glColor3f(0, 0, 1);
  glRectf(0, 0, kW, kH);
  glColor3f(1, 0, 0);
  glRectf(0, 0, kW, kH);  // coplanar, LESS: hidden
  EXPECT_EQ(LitCount(), 0);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0, -1);  // one unit is enough
  glRectf(0, 0, kW, kH);
  EXPECT_EQ(LitCount(), kW * kH);
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonOffset(0, 1);
  glRectf(0, 0, kW, kH);
  EXPECT_EQ(LitCount(), 0);
}

TEST_F(Polygon, StippleRoundTripsThroughThePixelStore) {
  std::array<GLubyte, 128> pattern;
  for (int i = 0; i < 128; ++i) pattern[i] = static_cast<GLubyte>(i * 37 + 1);
  glPolygonStipple(pattern.data());
  std::array<GLubyte, 128> back{};
  glGetPolygonStipple(back.data());
  EXPECT_EQ(back, pattern);
  // LSB first on unpacking and MSB first on packing reverses each byte's bits.
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPolygonStipple(pattern.data());
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glGetPolygonStipple(back.data());
  for (int i = 0; i < 128; ++i) {
    GLubyte r = 0;
    for (int b = 0; b < 8; ++b) r |= ((pattern[i] >> b) & 1) << (7 - b);
    EXPECT_EQ(back[i], r) << i;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(Polygon, StippleMasksFillsFromTheWindowOrigin) {
  std::array<GLubyte, 128> pattern{};
  for (int y = 0; y < 32; ++y) pattern[y * 4] = y % 2 ? 0x00 : 0x80;  // x % 32 == 0, even y
  glPolygonStipple(pattern.data());
  glEnable(GL_POLYGON_STIPPLE);
  EXPECT_TRUE(glIsEnabled(GL_POLYGON_STIPPLE));
  FullQuad();
  EXPECT_EQ(LitCount(), kH / 2);
  EXPECT_TRUE(Lit(0, 0));
  EXPECT_TRUE(Lit(0, 2));
  EXPECT_FALSE(Lit(0, 1));
  glPushAttrib(GL_POLYGON_STIPPLE_BIT);
  pattern.fill(0xff);
  glPolygonStipple(pattern.data());
  glPopAttrib();
  glClear(GL_COLOR_BUFFER_BIT);
  FullQuad();
  EXPECT_EQ(LitCount(), kH / 2);
  // LINE mode is not stippled.
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glRectf(3.5f, 3.5f, 10.5f, 10.5f);
  EXPECT_TRUE(Lit(3, 5));
}

}  // namespace
}  // namespace utahgl_test
