// Client clip planes (§2.12), polygon antialiasing, modes, offset and stipple (§3.5.3-§3.5.6):
// their errors, state, display lists, attribute groups and pixels, through the
// public API.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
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

TEST_F(Polygon, SmoothIsAnEnableOfThePolygonAndEnableGroups) {
  EXPECT_FALSE(glIsEnabled(GL_POLYGON_SMOOTH));
  glEnable(GL_POLYGON_SMOOTH);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_TRUE(glIsEnabled(GL_POLYGON_SMOOTH));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_POLYGON_SMOOTH, &b);
  EXPECT_EQ(b, GL_TRUE);
  for (GLbitfield group : {GLbitfield{GL_POLYGON_BIT}, GLbitfield{GL_ENABLE_BIT}}) {
    glPushAttrib(group);
    glDisable(GL_POLYGON_SMOOTH);
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_SMOOTH));
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_POLYGON_SMOOTH));
  }
  glPushAttrib(GL_LINE_BIT | GL_POLYGON_STIPPLE_BIT);  // neither holds it
  glDisable(GL_POLYGON_SMOOTH);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_POLYGON_SMOOTH));
  // Between Begin and End the enable fails and changes nothing.
  glBegin(GL_TRIANGLES);
  glEnable(GL_POLYGON_SMOOTH);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_FALSE(glIsEnabled(GL_POLYGON_SMOOTH));
  // Compiled into a list, it takes effect when the list runs.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(GL_POLYGON_SMOOTH);
  glEndList();
  EXPECT_FALSE(glIsEnabled(GL_POLYGON_SMOOTH));
  glCallList(list);
  EXPECT_TRUE(glIsEnabled(GL_POLYGON_SMOOTH));
  glDeleteLists(list, 1);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// The area of pixel (px, py) inside the convex polygon xy (counter-clockwise),
// estimated from a 64 x 64 grid of sample points: a method independent of the
// rasterizer's, accurate to about 64 / 4096 per edge crossing the pixel.
double SampledArea(const std::vector<std::array<double, 2>>& xy, int px, int py) {
  constexpr int kGrid = 64;
  int inside = 0;
  for (int j = 0; j < kGrid; ++j) {
    for (int i = 0; i < kGrid; ++i) {
      const double x = px + (i + 0.5) / kGrid, y = py + (j + 0.5) / kGrid;
      bool in = true;
      for (size_t k = 0; k < xy.size() && in; ++k) {
        const auto& p = xy[k];
        const auto& q = xy[(k + 1) % xy.size()];
        in = (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]) >= 0;
      }
      inside += in;
    }
  }
  return static_cast<double>(inside) / (kGrid * kGrid);
}

// §3.5.3: with POLYGON_SMOOTH, the alpha each pixel keeps (the colour's alpha
// is 1, blending off) is the area of it the polygon covers.
void ExpectCoverage(const std::vector<uint8_t>& buffer,
                    const std::vector<std::array<double, 2>>& xy) {
  double total = 0, expected_total = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double expected = SampledArea(xy, x, y);
      const int alpha = buffer[(y * kW + x) * 4 + 3];
      EXPECT_NEAR(alpha, 255.0 * expected, 5.0) << "pixel " << x << ", " << y;
      total += alpha / 255.0;
      expected_total += expected;
    }
  }
  double twice_area = 0;  // the shoelace formula
  for (size_t k = 0; k < xy.size(); ++k) {
    const auto& p = xy[k];
    const auto& q = xy[(k + 1) % xy.size()];
    twice_area += p[0] * q[1] - q[0] * p[1];
  }
  EXPECT_NEAR(total, twice_area / 2, 0.25);
  EXPECT_NEAR(expected_total, twice_area / 2, 0.25);
}

TEST_F(Polygon, SmoothCoverageIsTheCoveredArea) {
  glEnable(GL_POLYGON_SMOOTH);
  glColor4f(1, 1, 1, 1);
  // Vertices on the 1/256 sub-pixel grid, so snapping moves none of them.
  const std::vector<std::array<double, 2>> triangle = {{1.25, 2.5}, {14.75, 4.125}, {6.5, 13.875}};
  glBegin(GL_TRIANGLES);
  for (const auto& v : triangle) glVertex2d(v[0], v[1]);
  glEnd();
  ExpectCoverage(buffer_, triangle);
  // A quad is one polygon: the diagonal splitting it is no edge.
  glClear(GL_COLOR_BUFFER_BIT);
  const std::vector<std::array<double, 2>> quad = {
      {2.375, 1.75}, {13.5, 3.25}, {14.25, 12.625}, {1.5, 14.0}};
  glBegin(GL_QUADS);
  for (const auto& v : quad) glVertex2d(v[0], v[1]);
  glEnd();
  ExpectCoverage(buffer_, quad);
  for (int i = 4; i < 11; ++i) EXPECT_EQ(buffer_[(i * kW + i) * 4 + 3], 255) << i;
  // So is a hexagon, split into a fan of four triangles around its first vertex.
  glClear(GL_COLOR_BUFFER_BIT);
  const std::vector<std::array<double, 2>> hexagon = {{7.125, 0.75},  {13.5, 3.375}, {14.75, 9.5},
                                                      {9.25, 15.125}, {2.5, 12.25},  {0.875, 5.0}};
  glBegin(GL_POLYGON);
  for (const auto& v : hexagon) glVertex2d(v[0], v[1]);
  glEnd();
  ExpectCoverage(buffer_, hexagon);
}

TEST_F(Polygon, SmoothHalfCoveredColumnHalvesAlpha) {
  glEnable(GL_POLYGON_SMOOTH);
  glColor4f(1, 1, 1, 1);
  glRectf(-2.0f, -2.0f, 8.5f, kH + 2.0f);  // its right edge halves column 8
  for (int y = 0; y < kH; ++y) {
    EXPECT_EQ(buffer_[(y * kW + 7) * 4 + 3], 255);
    EXPECT_NEAR(buffer_[(y * kW + 8) * 4 + 3], 127.5, 1.0);
    EXPECT_EQ(buffer_[(y * kW + 9) * 4 + 3], 0);  // no fragment
  }
}

TEST_F(Polygon, SmoothWhollyCoveredPixelsKeepTheirAlpha) {
  glEnable(GL_POLYGON_SMOOTH);
  const float alpha = 0.6f;
  glColor4f(0.2f, 0.4f, 1.0f, alpha);
  glRectf(-3.0f, -3.0f, kW + 3.0f, kH + 3.0f);
  const int expected = static_cast<int>(alpha * 255.0f + 0.5f);  // 153, as without smoothing
  for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(buffer_[i * 4 + 3], expected) << i;
}

TEST_F(Polygon, SmoothTrianglesSaturateToFullCoverageFrontToBack) {
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  glColor4f(1, 1, 1, 1);
  // Two triangles sharing the edge (2, 1)-(14, 15): each pixel it crosses is
  // shared, and their coverages add up to the whole pixel.
  glBegin(GL_TRIANGLES);
  glVertex2f(2, 1);
  glVertex2f(14, 1);
  glVertex2f(14, 15);
  glVertex2f(2, 1);
  glVertex2f(14, 15);
  glVertex2f(2, 15);
  glEnd();
  for (int y = 2; y < 14; ++y) {
    for (int x = 3; x < 13; ++x) EXPECT_GE(buffer_[(y * kW + x) * 4 + 3], 252) << x << ", " << y;
  }
}

TEST_F(Polygon, SmoothSurvivesBadAndClippedPolygons) {
  glEnable(GL_POLYGON_SMOOTH);
  glColor4f(1, 1, 1, 1);
  const float nan = std::nanf(""), inf = std::numeric_limits<float>::infinity();
  glBegin(GL_POLYGON);  // a vertex that is not a number
  glVertex2f(1, 1);
  glVertex2f(nan, 3);
  glVertex2f(9, 12);
  glVertex2f(2, 10);
  glEnd();
  glBegin(GL_QUADS);  // repeated vertices, no area, infinity
  glVertex2f(3, 3);
  glVertex2f(3, 3);
  glVertex2f(3, 3);
  glVertex2f(8, 8);
  glVertex2f(1, 1);
  glVertex2f(inf, 1);
  glVertex2f(5, 9);
  glVertex2f(1, 9);
  glEnd();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // A quad far beyond the guard band is clipped first: wholly covered pixels,
  // the diagonal's included, keep their alpha.
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUADS);
  glVertex2f(-1e6f, -2.0f);
  glVertex2f(1e6f, -2.0f);
  glVertex2f(1e6f, kH + 1.0f);
  glVertex2f(-1e6f, kH + 1.0f);
  glEnd();
  for (int i = 0; i < kW * kH; ++i) ASSERT_EQ(buffer_[i * 4 + 3], 255) << i;
}

}  // namespace
}  // namespace utahgl_test
