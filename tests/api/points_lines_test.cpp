// §3.3-3.4: point size and parameters, line width and stipple: defaults,
// errors (the failed call changes nothing), clamping, and what they draw.
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiPointsLines = GLTest;

constexpr GLenum kBogus = 0x7ABC;  // no GL enum has this value

TEST_F(ApiPointsLines, Defaults) {
  EXPECT_EQ(GetFloats(GL_POINT_SIZE, 1), std::vector<float>{1.0f});
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_MIN, 1), std::vector<float>{0.0f});
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_MAX, 1), std::vector<float>{255.0f});
  EXPECT_EQ(GetFloats(GL_POINT_FADE_THRESHOLD_SIZE, 1), std::vector<float>{1.0f});
  EXPECT_EQ(GetFloats(GL_POINT_DISTANCE_ATTENUATION, 3), (std::vector<float>{1.0f, 0.0f, 0.0f}));
  EXPECT_EQ(GetFloats(GL_LINE_WIDTH, 1), std::vector<float>{1.0f});
  EXPECT_EQ(GetFloats(GL_LINE_STIPPLE_PATTERN, 1), std::vector<float>{65535.0f});
  EXPECT_EQ(GetFloats(GL_LINE_STIPPLE_REPEAT, 1), std::vector<float>{1.0f});
  EXPECT_EQ(glIsEnabled(GL_LINE_STIPPLE), GL_FALSE);
  // Table 6.30: the supported ranges (Mesa's values).
  EXPECT_EQ(GetFloats(GL_ALIASED_POINT_SIZE_RANGE, 2), (std::vector<float>{1.0f, 255.0f}));
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_RANGE, 2), (std::vector<float>{1.0f, 255.0f}));
  EXPECT_EQ(GetFloats(GL_ALIASED_LINE_WIDTH_RANGE, 2), (std::vector<float>{1.0f, 255.0f}));
  EXPECT_EQ(GetFloats(GL_LINE_WIDTH_RANGE, 2), (std::vector<float>{1.0f, 255.0f}));
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_GRANULARITY, 1), std::vector<float>{0.1f});
  EXPECT_EQ(GetFloats(GL_LINE_WIDTH_GRANULARITY, 1), std::vector<float>{0.1f});
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

struct Case {
  const char* what;
  std::function<void()> call;
  GLenum error;
};

TEST_F(ApiPointsLines, ErrorsChangeNothing) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  static const GLfloat attenuation[3] = {1.0f, 2.0f, 3.0f};
  glPointSize(3.0f);
  glLineWidth(2.0f);
  glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
  const std::vector<Case> cases = {
      {"PointSize 0", [] { glPointSize(0.0f); }, GL_INVALID_VALUE},
      {"PointSize -1", [] { glPointSize(-1.0f); }, GL_INVALID_VALUE},
      {"PointSize NaN", [&] { glPointSize(nan); }, GL_INVALID_VALUE},
      {"LineWidth 0", [] { glLineWidth(0.0f); }, GL_INVALID_VALUE},
      {"LineWidth -2", [] { glLineWidth(-2.0f); }, GL_INVALID_VALUE},
      {"PointParameter MIN -1", [] { glPointParameterf(GL_POINT_SIZE_MIN, -1.0f); },
       GL_INVALID_VALUE},
      {"PointParameter MAX -1", [] { glPointParameteri(GL_POINT_SIZE_MAX, -1); }, GL_INVALID_VALUE},
      {"PointParameter FADE -0.5", [] { glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -0.5f); },
       GL_INVALID_VALUE},
      {"PointParameter bogus", [] { glPointParameterf(kBogus, 1.0f); }, GL_INVALID_ENUM},
      {"PointParameterfv bogus", [] { glPointParameterfv(kBogus, attenuation); }, GL_INVALID_ENUM},
      {"inside Begin/End",
       [] {
         glBegin(GL_POINTS);
         glPointSize(5.0f);
         glLineWidth(5.0f);
         glLineStipple(3, 0x1234);
         glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
         glEnd();
       },
       GL_INVALID_OPERATION},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    ASSERT_GL_ERROR(GL_NO_ERROR);
    const Snapshot before = TakeSnapshot();
    c.call();
    EXPECT_GL_ERROR(c.error);
    EXPECT_TRUE(SameState(before, TakeSnapshot()));
  }
}

TEST_F(ApiPointsLines, ValuesAsGiven) {
  // §3.3-3.4: the state is the value given; only rasterization rounds and clamps.
  glPointSize(300.5f);
  glLineWidth(0.25f);
  glPointParameterf(GL_POINT_SIZE_MAX, 1000.0f);
  glPointParameteri(GL_POINT_SIZE_MIN, 3);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 0.0f);
  static const GLint attenuation[3] = {0, -2, 5};  // negative factors are no error
  glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetFloats(GL_POINT_SIZE, 1), std::vector<float>{300.5f});
  EXPECT_EQ(GetFloats(GL_LINE_WIDTH, 1), std::vector<float>{0.25f});
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_MAX, 1), std::vector<float>{1000.0f});
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_MIN, 1), std::vector<float>{3.0f});
  EXPECT_EQ(GetFloats(GL_POINT_FADE_THRESHOLD_SIZE, 1), std::vector<float>{0.0f});
  EXPECT_EQ(GetFloats(GL_POINT_DISTANCE_ATTENUATION, 3), (std::vector<float>{0.0f, -2.0f, 5.0f}));
}

TEST_F(ApiPointsLines, StippleFactorClampedToOneThrough256) {
  const std::pair<GLint, float> factors[] = {{0, 1.0f},     {-7, 1.0f},    {1, 1.0f},
                                             {256, 256.0f}, {257, 256.0f}, {100000, 256.0f}};
  for (const auto& [factor, kept] : factors) {
    glLineStipple(factor, 0xa5c3);
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(GetFloats(GL_LINE_STIPPLE_REPEAT, 1), std::vector<float>{kept}) << factor;
    EXPECT_EQ(GetFloats(GL_LINE_STIPPLE_PATTERN, 1), std::vector<float>{0xa5c3});
  }
}

TEST_F(ApiPointsLines, AttributeGroupsAndLists) {
  glPushAttrib(GL_POINT_BIT | GL_LINE_BIT);
  glPointSize(4.0f);
  glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
  glLineWidth(3.0f);
  glLineStipple(5, 0x00f0);
  glEnable(GL_LINE_STIPPLE);
  glPopAttrib();
  EXPECT_EQ(GetFloats(GL_POINT_SIZE, 1), std::vector<float>{1.0f});
  EXPECT_EQ(GetFloats(GL_POINT_SIZE_MIN, 1), std::vector<float>{0.0f});
  EXPECT_EQ(GetFloats(GL_LINE_WIDTH, 1), std::vector<float>{1.0f});
  EXPECT_EQ(GetFloats(GL_LINE_STIPPLE_REPEAT, 1), std::vector<float>{1.0f});
  EXPECT_EQ(glIsEnabled(GL_LINE_STIPPLE), GL_FALSE);

  // §5.4: the commands are compiled; their errors arise when the list runs.
  glNewList(1, GL_COMPILE);
  glPointSize(6.0f);
  glLineStipple(2, 0x0ff0);
  glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetFloats(GL_POINT_SIZE, 1), std::vector<float>{1.0f});
  glCallList(1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(GetFloats(GL_POINT_SIZE, 1), std::vector<float>{6.0f});
  EXPECT_EQ(GetFloats(GL_LINE_STIPPLE_PATTERN, 1), std::vector<float>{0x0ff0});
}

// §3.3, §3.4.2: POINT_SMOOTH and LINE_SMOOTH are enables of their attribute
// groups and of ENABLE_BIT; table 6.30 gives the smooth ranges.
TEST_F(ApiPointsLines, SmoothEnables) {
  for (const GLenum cap : {GL_POINT_SMOOTH, GL_LINE_SMOOTH}) {
    SCOPED_TRACE(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
    glEnable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_TRUE);
    GLboolean b = GL_FALSE;
    glGetBooleanv(cap, &b);
    EXPECT_EQ(b, GL_TRUE);
    glDisable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
    // Inside Begin/End the call fails and changes nothing.
    glBegin(GL_POINTS);
    glEnable(cap);
    glEnd();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
  }
  EXPECT_EQ(GetFloats(GL_SMOOTH_POINT_SIZE_RANGE, 2), (std::vector<float>{1.0f, 255.0f}));
  EXPECT_EQ(GetFloats(GL_SMOOTH_POINT_SIZE_GRANULARITY, 1), std::vector<float>{0.1f});
  EXPECT_EQ(GetFloats(GL_SMOOTH_LINE_WIDTH_RANGE, 2), (std::vector<float>{1.0f, 255.0f}));
  EXPECT_EQ(GetFloats(GL_SMOOTH_LINE_WIDTH_GRANULARITY, 1), std::vector<float>{0.1f});
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiPointsLines, SmoothEnablesInAttributeGroups) {
  const std::pair<GLbitfield, GLenum> groups[] = {{GL_POINT_BIT, GL_POINT_SMOOTH},
                                                  {GL_LINE_BIT, GL_LINE_SMOOTH},
                                                  {GL_ENABLE_BIT, GL_POINT_SMOOTH},
                                                  {GL_ENABLE_BIT, GL_LINE_SMOOTH}};
  for (const auto& [bit, cap] : groups) {
    SCOPED_TRACE(cap);
    glPushAttrib(bit);
    glEnable(cap);
    glPopAttrib();
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
    glEnable(cap);
    glPushAttrib(bit);
    glDisable(cap);
    glPopAttrib();
    EXPECT_EQ(glIsEnabled(cap), GL_TRUE);
    glDisable(cap);
  }
  // Another group leaves them alone.
  glPushAttrib(GL_POLYGON_BIT);
  glEnable(GL_LINE_SMOOTH);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_LINE_SMOOTH), GL_TRUE);
  // §5.4: recorded in lists.
  glNewList(1, GL_COMPILE);
  glEnable(GL_POINT_SMOOTH);
  glEndList();
  EXPECT_EQ(glIsEnabled(GL_POINT_SMOOTH), GL_FALSE);
  glCallList(1);
  EXPECT_EQ(glIsEnabled(GL_POINT_SMOOTH), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Rendering in window coordinates on the 32 x 32 buffer.
class PointsLinesDrawing : public GLTest {
 protected:
  void SetUp() override {
    GLTest::SetUp();
    glViewport(0, 0, kWidth, kHeight);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  bool Drawn(int x, int y) const { return Pixel(x, y)[0] != 0; }
  int Count() const {
    int n = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) n += Drawn(x, y);
    return n;
  }
  void Line(GLenum mode, const std::vector<std::pair<float, float>>& v) {
    glBegin(mode);
    for (const auto& [x, y] : v) glVertex2f(x, y);
    glEnd();
  }
};

// §3.4.2: w fragments per column, centred on the segment; widths round to nearest.
TEST_F(PointsLinesDrawing, WideLineColumns) {
  const std::pair<float, int> widths[] = {{3.0f, 3}, {0.2f, 1}, {2.6f, 3}, {4.0f, 4}};
  for (const auto& [width, rows] : widths) {
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(width);
    Line(GL_LINES, {{2.5f, 10.3f}, {12.5f, 10.3f}});
    SCOPED_TRACE(width);
    EXPECT_EQ(Count(), 10 * rows);
    // Rows whose centres lie within w/2 of y = 10.3.
    for (int y = 0; y < kHeight; ++y) {
      EXPECT_EQ(Drawn(5, y), std::fabs(y + 0.5f - 10.3f) < rows / 2.0f) << y;
    }
  }
}

// §3.4.2: s counts fragments from each glBegin and each segment of LINES, and
// runs on through strips; bit floor(s / r) mod 16 decides.
TEST_F(PointsLinesDrawing, StippleCounter) {
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x0005);  // bits 0 and 2: fragments 0-1 and 4-5 of every 32
  Line(GL_LINES, {{0.5f, 1.5f}, {3.5f, 1.5f}, {3.5f, 1.5f}, {10.5f, 1.5f}});
  Line(GL_LINE_STRIP, {{0.5f, 3.5f}, {3.5f, 3.5f}, {10.5f, 3.5f}});
  std::string lines, strip;
  for (int x = 0; x < 10; ++x) {
    lines += Drawn(x, 1) ? '#' : '.';
    strip += Drawn(x, 3) ? '#' : '.';
  }
  EXPECT_EQ(lines, "##.##..##.");  // the second segment restarts at x = 3
  EXPECT_EQ(strip, "##..##....");
  // Wide lines keep or drop whole columns.
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(3.0f);
  Line(GL_LINES, {{0.5f, 10.5f}, {8.5f, 10.5f}});
  for (int x = 0; x < 8; ++x) {
    const bool on = x / 2 == 0 || x / 2 == 2;
    for (int y = 9; y <= 11; ++y) EXPECT_EQ(Drawn(x, y), on) << x << "," << y;
  }
  EXPECT_EQ(Count(), 12);
}

// §3.3: a square of the rounded size; odd sizes centre on the point's pixel,
// even ones on the nearest pixel corner.
TEST_F(PointsLinesDrawing, WidePointSquares) {
  struct P {
    float size, x, y;
    int x0, y0, w;
  };
  const P points[] = {{3.0f, 10.2f, 10.9f, 9, 9, 3},
                      {4.0f, 10.2f, 10.9f, 8, 9, 4},
                      {0.1f, 10.2f, 10.9f, 10, 10, 1},
                      {5.4f, 20.5f, 20.5f, 18, 18, 5}};
  for (const P& p : points) {
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(p.size);
    Line(GL_POINTS, {{p.x, p.y}});
    SCOPED_TRACE(p.size);
    EXPECT_EQ(Count(), p.w * p.w);
    EXPECT_TRUE(Drawn(p.x0, p.y0));
    EXPECT_TRUE(Drawn(p.x0 + p.w - 1, p.y0 + p.w - 1));
  }
}

// §3.4.2: a smooth line's fragments take the area of the width-wide rectangle
// in their square as coverage, which multiplies alpha (§3.11).
TEST_F(PointsLinesDrawing, SmoothLineCoverage) {
  glEnable(GL_LINE_SMOOTH);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  Line(GL_LINES, {{4.0f, 10.0f}, {28.0f, 10.0f}});
  // Rows 9 and 10 hold half of the rectangle each; none lies beyond.
  for (int x = 4; x < 28; ++x) {
    EXPECT_NEAR(Pixel(x, 9)[3], 128, 1) << x;
    EXPECT_NEAR(Pixel(x, 10)[3], 128, 1) << x;
    EXPECT_EQ(Pixel(x, 8)[3], 0) << x;
    EXPECT_EQ(Pixel(x, 11)[3], 0) << x;
  }
  // Width 3 at y = 10.25 spans [8.75, 11.75]: rows 9-10 whole, 8 by 1/4, 11 by 3/4.
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(3.0f);
  Line(GL_LINES, {{4.0f, 10.25f}, {28.0f, 10.25f}});
  EXPECT_NEAR(Pixel(16, 8)[3], 64, 1);
  EXPECT_EQ(Pixel(16, 9)[3], 255);
  EXPECT_EQ(Pixel(16, 10)[3], 255);
  EXPECT_NEAR(Pixel(16, 11)[3], 191, 1);
  EXPECT_EQ(Pixel(16, 12)[3], 0);
  // The ends: half a pixel in, x = 4.0 ends at a pixel edge.
  EXPECT_EQ(Pixel(3, 10)[3], 0);
  EXPECT_EQ(Pixel(4, 10)[3], 255);
}

// §3.4.2: the stipple keeps or drops each 1-pixel rectangle from the start.
TEST_F(PointsLinesDrawing, SmoothLineStipple) {
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x00ff);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  Line(GL_LINES, {{0.0f, 10.5f}, {24.0f, 10.5f}});
  std::string row;
  for (int x = 0; x < 24; ++x) row += Pixel(x, 10)[3] == 255 ? '#' : Drawn(x, 10) ? '+' : '.';
  EXPECT_EQ(row, "########.......+########");
}

// §3.3: a smooth point's fragments cover the pixel squares its disc meets with
// the area they share: squares inside the disc fully, the total its area
// wherever the point lies (§3.2, rule 3).
TEST_F(PointsLinesDrawing, SmoothPointCoverage) {
  glEnable(GL_POINT_SMOOTH);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glPointSize(6.0f);
  for (const auto& [x, y] : {std::pair{16.0f, 16.0f}, {16.3f, 15.8f}, {10.5f, 20.5f}}) {
    glClear(GL_COLOR_BUFFER_BIT);
    Line(GL_POINTS, {{x, y}});
    SCOPED_TRACE(x);
    double total = 0.0;
    for (int j = 0; j < kHeight; ++j)
      for (int i = 0; i < kWidth; ++i) total += Pixel(i, j)[3] / 255.0;
    EXPECT_NEAR(total, 9.0 * M_PI, 0.1);
    EXPECT_EQ(Pixel(static_cast<int>(x), static_cast<int>(y))[3], 255);
    EXPECT_EQ(Pixel(static_cast<int>(x) + 4, static_cast<int>(y))[3], 0);
  }
  // Nothing for NaN or infinite positions.
  glClear(GL_COLOR_BUFFER_BIT);
  Line(GL_POINTS, {{std::numeric_limits<float>::quiet_NaN(), 3.0f},
                   {std::numeric_limits<float>::infinity(), 3.0f}});
  EXPECT_EQ(Count(), 0);
}

// §3.3: the derived size, size / sqrt(a + b d + c d^2) clamped to [min, max].
TEST_F(PointsLinesDrawing, AttenuatedAndClampedSizes) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kWidth, 0, kHeight, 0, 100);
  static const GLfloat quadratic[3] = {0.0f, 0.0f, 1.0f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPointSize(20.0f);
  // Distance 4 from the eye: 20 / 4 = 5 (the point lies at (0, 0, -4) in eye space).
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -4.0f);
  glMatrixMode(GL_PROJECTION);
  glTranslatef(16.5f, 16.5f, 0.0f);
  Line(GL_POINTS, {{0.0f, 0.0f}});
  EXPECT_EQ(Count(), 25);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointParameterf(GL_POINT_SIZE_MAX, 3.0f);
  Line(GL_POINTS, {{0.0f, 0.0f}});
  EXPECT_EQ(Count(), 9);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointParameterf(GL_POINT_SIZE_MAX, 100.0f);
  glPointParameterf(GL_POINT_SIZE_MIN, 7.0f);
  Line(GL_POINTS, {{0.0f, 0.0f}});
  EXPECT_EQ(Count(), 49);
}

// §3.3: smooth points take the derived size as their diameter; without
// multisampling the fade threshold neither widens them nor fades their alpha.
TEST_F(PointsLinesDrawing, SmoothAttenuatedPoints) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kWidth, 0, kHeight, 0, 100);
  glTranslatef(16.3f, 15.6f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -4.0f);  // eye distance 4
  static const GLfloat quadratic[3] = {0.0f, 0.0f, 1.0f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 10.0f);
  glEnable(GL_POINT_SMOOTH);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  auto total = [&] {
    double sum = 0.0;
    for (int j = 0; j < kHeight; ++j)
      for (int i = 0; i < kWidth; ++i) sum += Pixel(i, j)[3] / 255.0;
    return sum;
  };
  const std::pair<float, float> sizes[] = {{20.0f, 5.0f}, {30.0f, 7.5f}, {8.0f, 2.0f}};
  for (const auto& [size, derived] : sizes) {
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(size);
    Line(GL_POINTS, {{0.0f, 0.0f}});
    SCOPED_TRACE(size);
    EXPECT_NEAR(total(), M_PI * derived * derived / 4.0, 0.1);
    EXPECT_EQ(Pixel(16, 15)[3], 255);
  }
  // POINT_SIZE_MAX clamps the smooth size too.
  glClear(GL_COLOR_BUFFER_BIT);
  glPointParameterf(GL_POINT_SIZE_MAX, 3.0f);
  glPointSize(20.0f);
  Line(GL_POINTS, {{0.0f, 0.0f}});
  EXPECT_NEAR(total(), M_PI * 9.0 / 4.0, 0.1);
}

}  // namespace
}  // namespace utahgl_test
