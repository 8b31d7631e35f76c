// Selection and feedback (§5.2-5.3): glRenderMode, the name stack, hit
// records, feedback tokens of every type, their errors and state (tables
// 6.26-6.27), through the public API on an OSMesa context.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

constexpr int kW = 16, kH = 16;

class RenderMode : public GLTest {
 protected:
  RenderMode() : GLTest({.width = kW, .height = kH, .depth_bits = 16}) {}
  void SetUp() override {
    GLTest::SetUp();
    glClear(GL_COLOR_BUFFER_BIT);  // zeros, not the canary
    // Window x, y equal object x, y; window z = 0.5 - z / 2.
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kW, 0, kH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    ASSERT_GL_ERROR(GL_NO_ERROR);
  }

  static void Quad(float x0, float y0, float x1, float y1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
  }
};

// §5.2: depth values scaled to 2^32 - 1; the float window z allows a few ulps.
constexpr double kDepthUnit = 4294967295.0;
#define EXPECT_HIT_DEPTH(word, z) EXPECT_NEAR(static_cast<double>(word), (z)*kDepthUnit, 1024.0)

TEST_F(RenderMode, InitialState) {
  EXPECT_EQ(GetInt(GL_RENDER_MODE), GL_RENDER);
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), 0);
  EXPECT_GE(GetInt(GL_MAX_NAME_STACK_DEPTH), 64);
  EXPECT_EQ(GetInt(GL_SELECTION_BUFFER_SIZE), 0);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_SIZE), 0);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_TYPE), GL_2D);
  void* p = &p;
  glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  EXPECT_EQ(p, nullptr);
  p = &p;
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  EXPECT_EQ(p, nullptr);
  EXPECT_EQ(glRenderMode(GL_RENDER), 0);  // RENDER to RENDER returns 0
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(RenderMode, ModeErrorsLeaveTheModeAlone) {
  EXPECT_EQ(glRenderMode(GL_POINT), 0);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  // §5.2-5.3: no buffer given yet.
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_RENDER_MODE), GL_RENDER);
  // A zero-sized buffer is a buffer.
  glSelectBuffer(0, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glBegin(GL_POINTS);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_RENDER_MODE), GL_RENDER);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_RENDER_MODE), GL_SELECT);
}

TEST_F(RenderMode, BufferErrors) {
  GLuint sel[8];
  GLfloat fb[8];
  glSelectBuffer(-1, sel);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(GetInt(GL_SELECTION_BUFFER_SIZE), 0);
  glFeedbackBuffer(-1, GL_3D, fb);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glFeedbackBuffer(8, GL_RGBA, fb);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_SIZE), 0);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_TYPE), GL_2D);

  glSelectBuffer(8, sel);
  glFeedbackBuffer(8, GL_3D_COLOR, fb);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_SELECTION_BUFFER_SIZE), 8);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_SIZE), 8);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_TYPE), GL_3D_COLOR);
  void* p = nullptr;
  glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  EXPECT_EQ(p, sel);
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  EXPECT_EQ(p, fb);

  // §5.2-5.3: not while in the buffer's own mode.
  GLuint other_sel[4];
  GLfloat other_fb[4];
  glRenderMode(GL_SELECT);
  glSelectBuffer(4, other_sel);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_SELECTION_BUFFER_SIZE), 8);
  glFeedbackBuffer(4, GL_2D, other_fb);  // allowed in SELECT mode
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glRenderMode(GL_FEEDBACK);
  glFeedbackBuffer(8, GL_3D, fb);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_SIZE), 4);
  EXPECT_EQ(GetInt(GL_FEEDBACK_BUFFER_TYPE), GL_2D);
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  EXPECT_EQ(p, other_fb);
}

TEST_F(RenderMode, NameStackRules) {
  // §5.2: outside selection mode the name commands do nothing, without error.
  glPushName(1);
  glLoadName(2);
  glPopName();
  glPopName();
  glInitNames();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), 0);

  GLuint sel[16];
  glSelectBuffer(16, sel);
  glRenderMode(GL_SELECT);
  glLoadName(3);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glPopName();
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  const int max = GetInt(GL_MAX_NAME_STACK_DEPTH);
  for (int i = 0; i < max; ++i) glPushName(i);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), max);
  glPushName(99);
  EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), max);
  glPopName();
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), max - 1);
  glInitNames();
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), 0);
  glPushName(5);
  glBegin(GL_POINTS);
  glPushName(6);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), 1);
  EXPECT_EQ(glRenderMode(GL_RENDER), 0);  // nothing hit
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), 0);
}

TEST_F(RenderMode, HitRecordsCarryNamesAndDepthRange) {
  std::array<GLuint, 32> sel;
  sel.fill(0xdeadbeef);
  glSelectBuffer(static_cast<GLsizei>(sel.size()), sel.data());
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::vector<uint8_t> before = Image();
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(7);
  Quad(2, 2, 6, 6, 0.5f);      // window z 0.25
  Quad(8, 8, 12, 12, 0.0f);    // window z 0.5: the same record
  glLoadName(8);               // writes {1, 0.25, 0.5, 7}
  Quad(20, 20, 30, 30, 0.0f);  // outside the view volume: no hit
  glPushName(9);               // no record
  glBegin(GL_TRIANGLES);       // clipped by the near plane at z = 1: depths from 0 to 0.5
  glVertex3f(2, 2, 0);
  glVertex3f(10, 2, 3);
  glVertex3f(2, 10, 0);
  glEnd();
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(Image(), before);  // §5.2: nothing rasterized

  EXPECT_EQ(sel[0], 1u);
  EXPECT_HIT_DEPTH(sel[1], 0.25);
  EXPECT_HIT_DEPTH(sel[2], 0.5);
  EXPECT_EQ(sel[3], 7u);
  EXPECT_EQ(sel[4], 2u);
  EXPECT_EQ(sel[5], 0u);  // the clipped vertex lies on the near plane
  EXPECT_HIT_DEPTH(sel[6], 0.5);
  EXPECT_EQ(sel[7], 8u);
  EXPECT_EQ(sel[8], 9u);
  EXPECT_EQ(sel[9], 0xdeadbeefu);
}

TEST_F(RenderMode, CulledPolygonsAndRasterPositions) {
  std::array<GLuint, 16> sel;
  sel.fill(0);
  glSelectBuffer(static_cast<GLsizei>(sel.size()), sel.data());
  glEnable(GL_CULL_FACE);
  glRenderMode(GL_SELECT);
  glPushName(1);
  glBegin(GL_TRIANGLES);  // clockwise: culled
  glVertex2f(2, 2);
  glVertex2f(2, 10);
  glVertex2f(10, 2);
  glEnd();
  glLoadName(2);
  glRasterPos3f(4, 4, -1);  // §5.2: a valid raster position hits (window z 1)
  glLoadName(3);
  glRasterPos2f(-4, 4);  // invalid: no hit
  EXPECT_EQ(glRenderMode(GL_RENDER), 1);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_HIT_DEPTH(sel[1], 1.0);
  EXPECT_EQ(sel[2], sel[1]);
  EXPECT_EQ(sel[3], 2u);
}

TEST_F(RenderMode, SelectionOverflowReturnsMinusOne) {
  std::array<GLuint, 6> sel;
  sel.fill(0xdeadbeef);
  glSelectBuffer(5, sel.data());
  glRenderMode(GL_SELECT);
  glPushName(1);
  glPushName(2);
  glPushName(3);
  Quad(2, 2, 6, 6, 0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  EXPECT_EQ(sel[0], 3u);  // as much of the record as fits
  EXPECT_EQ(sel[3], 1u);
  EXPECT_EQ(sel[4], 2u);
  EXPECT_EQ(sel[5], 0xdeadbeefu);
  // The next selection starts over.
  glRenderMode(GL_SELECT);
  glPushName(4);
  Quad(2, 2, 6, 6, 0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 1);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_EQ(sel[3], 4u);
}

// Table 5.2: the values per vertex of each type.
TEST_F(RenderMode, FeedbackVertexTypes) {
  struct Case {
    GLenum type;
    std::vector<float> values;
  };
  const std::vector<Case> cases = {
      {GL_2D, {3.0f, 5.0f}},
      {GL_3D, {3.0f, 5.0f, 0.25f}},
      {GL_3D_COLOR, {3.0f, 5.0f, 0.25f, 1.0f, 0.5f, 0.25f, 0.75f}},
      {GL_3D_COLOR_TEXTURE, {3.0f, 5.0f, 0.25f, 1.0f, 0.5f, 0.25f, 0.75f, 0.5f, 0.25f, 2.0f, 1.0f}},
      {GL_4D_COLOR_TEXTURE,
       {3.0f, 5.0f, 0.25f, 1.0f, 1.0f, 0.5f, 0.25f, 0.75f, 0.5f, 0.25f, 2.0f, 1.0f}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.type);
    std::array<GLfloat, 32> fb;
    fb.fill(-7.0f);
    glFeedbackBuffer(static_cast<GLsizei>(fb.size()), c.type, fb.data());
    glRenderMode(GL_FEEDBACK);
    glColor4f(2.0f, 0.5f, 0.25f, 0.75f);  // clamped
    glTexCoord4f(0.5f, 0.25f, 2.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex3f(3.0f, 5.0f, 0.5f);
    glEnd();
    const GLint n = glRenderMode(GL_RENDER);
    ASSERT_EQ(n, static_cast<GLint>(c.values.size()) + 1);
    EXPECT_EQ(fb[0], static_cast<GLfloat>(GL_POINT_TOKEN));
    for (size_t i = 0; i < c.values.size(); ++i) EXPECT_FLOAT_EQ(fb[i + 1], c.values[i]) << i;
    EXPECT_EQ(fb[n], -7.0f);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(RenderMode, FeedbackLinesPolygonsAndPassThrough) {
  std::array<GLfloat, 64> fb;
  fb.fill(-7.0f);
  glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_2D, fb.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_LINE_STRIP);  // LINE_RESET_TOKEN first, then LINE_TOKEN
  glVertex2f(1, 1);
  glVertex2f(2, 1);
  glVertex2f(2, 2);
  glEnd();
  glPassThrough(42.0f);
  glBegin(GL_LINES);  // every independent segment resets the stipple
  glVertex2f(1, 3);
  glVertex2f(-4, 3);  // clipped at x = 0
  glEnd();
  glBegin(GL_TRIANGLES);  // one corner past the right edge: a quadrilateral
  glVertex2f(8, 2);
  glVertex2f(24, 2);
  glVertex2f(8, 10);
  glEnd();
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);  // culled
  glVertex2f(8, 2);
  glVertex2f(8, 10);
  glVertex2f(24, 2);
  glEnd();
  const std::vector<float> expected = {
      GL_LINE_RESET_TOKEN, 1, 1, 2, 1, GL_LINE_TOKEN,    2, 1, 2, 2, GL_PASS_THROUGH_TOKEN, 42,
      GL_LINE_RESET_TOKEN, 1, 3, 0, 3, GL_POLYGON_TOKEN, 4};
  const GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, static_cast<GLint>(expected.size()) + 8);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(fb[i], expected[i]) << i;
  // The clipped polygon's corners, in some rotation of its winding order.
  const std::vector<std::array<float, 2>> corners = {{8, 2}, {16, 2}, {16, 6}, {8, 10}};
  int first = -1;
  for (int k = 0; k < 4; ++k)
    if (fb[expected.size()] == corners[k][0] && fb[expected.size() + 1] == corners[k][1]) first = k;
  ASSERT_GE(first, 0);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(fb[expected.size() + 2 * k], corners[(first + k) % 4][0], 1e-4) << k;
    EXPECT_NEAR(fb[expected.size() + 2 * k + 1], corners[(first + k) % 4][1], 1e-4) << k;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(RenderMode, FeedbackBitmapAndOverflow) {
  std::array<GLfloat, 8> fb;
  fb.fill(-7.0f);
  glFeedbackBuffer(5, GL_3D, fb.data());
  glRenderMode(GL_FEEDBACK);
  glRasterPos2f(4, 6);
  const GLubyte bits[1] = {0xff};
  glBitmap(8, 1, 0, 0, 2, 1, bits);  // moves the raster position
  glPassThrough(1.0f);               // does not fit
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  EXPECT_EQ(fb[0], static_cast<GLfloat>(GL_BITMAP_TOKEN));
  EXPECT_FLOAT_EQ(fb[1], 4.0f);
  EXPECT_FLOAT_EQ(fb[2], 6.0f);
  EXPECT_FLOAT_EQ(fb[3], 0.5f);
  EXPECT_EQ(fb[4], static_cast<GLfloat>(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[5], -7.0f);
  const std::vector<float> rp = GetFloats(GL_CURRENT_RASTER_POSITION, 4);
  EXPECT_FLOAT_EQ(rp[0], 6.0f);
  EXPECT_FLOAT_EQ(rp[1], 7.0f);
  EXPECT_EQ(Image(), std::vector<uint8_t>(kW * kH * 4, 0));  // nothing drawn
}

// §5.3: DrawPixels and CopyPixels return their token and the raster
// position instead of drawing; with an invalid raster position, nothing.
TEST_F(RenderMode, FeedbackPixelRectangles) {
  std::array<GLfloat, 32> fb;
  fb.fill(-7.0f);
  const std::array<GLubyte, 16> image = {255, 255, 255, 255, 255, 255, 255, 255,
                                         255, 255, 255, 255, 255, 255, 255, 255};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  glEndList();
  glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_3D, fb.data());
  glRenderMode(GL_FEEDBACK);
  glRasterPos3f(4, 6, 0.5f);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // nothing is read
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  glCopyPixels(0, 0, 0, 0, GL_DEPTH);  // as a DrawPixels of nothing
  glCallList(list);
  // Failed commands return nothing.
  glDrawPixels(2, 2, GL_RGBA, GL_FLOAT + 100, image.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glCopyPixels(0, 0, 2, 2, GL_STENCIL);  // no stencil buffer
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glRasterPos2f(-4, 6);  // invalid
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  const float d = GL_DRAW_PIXEL_TOKEN, c = GL_COPY_PIXEL_TOKEN;
  const std::vector<float> expected = {d, 4,     6, 0.25f, d, 4,     6, 0.25f, c, 4,
                                       6, 0.25f, c, 4,     6, 0.25f, d, 4,     6, 0.25f};
  const GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, static_cast<GLint>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(fb[i], expected[i]) << i;
  EXPECT_EQ(fb[n], -7.0f);
  EXPECT_EQ(Image(), std::vector<uint8_t>(kW * kH * 4, 0));  // nothing drawn
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §5.2: only RasterPos and primitives hit; pixel rectangles and bitmaps
// draw nothing in selection and record no hit.
TEST_F(RenderMode, PixelRectanglesMakeNoHits) {
  std::array<GLuint, 8> sel;
  sel.fill(0xdeadbeef);
  const std::array<GLubyte, 16> image = {255, 255, 255, 255, 255, 255, 255, 255,
                                         255, 255, 255, 255, 255, 255, 255, 255};
  const GLubyte bits[2] = {0xc0, 0xc0};
  glRasterPos2f(4, 6);
  glSelectBuffer(static_cast<GLsizei>(sel.size()), sel.data());
  glRenderMode(GL_SELECT);
  glPushName(1);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  glBitmap(2, 2, 0, 0, 1, 0, bits);
  EXPECT_EQ(glRenderMode(GL_RENDER), 0);
  EXPECT_EQ(sel[0], 0xdeadbeefu);
  EXPECT_EQ(Image(), std::vector<uint8_t>(kW * kH * 4, 0));
  EXPECT_FLOAT_EQ(GetFloats(GL_CURRENT_RASTER_POSITION, 4)[0], 5.0f);  // the bitmap moved it
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

void Triangle(const std::array<float, 6>& xy, const std::array<GLboolean, 3>& edge_flags) {
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 3; ++k) {
    glEdgeFlag(edge_flags[k]);
    glVertex2f(xy[2 * k], xy[2 * k + 1]);
  }
  glEnd();
  glEdgeFlag(GL_TRUE);
}

// §3.5.4, §5.3: a polygon in LINE mode returns its boundary edges (edge
// flags, §2.6.2) as lines, in POINT mode the vertices starting one as
// points; the stipple is reset at Begin only. Mesa 22.3 returns nothing for
// unfilled polygons in feedback (llvmpipe and softpipe alike).
TEST_F(RenderMode, FeedbackUnfilledPolygons) {
  std::array<GLfloat, 128> fb;
  fb.fill(-7.0f);
  const std::array<float, 6> ccw = {2, 2, 10, 2, 10, 10}, cw = {2, 2, 2, 10, 10, 2};
  glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_2D, fb.data());
  glRenderMode(GL_FEEDBACK);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  Triangle(ccw, {GL_TRUE, GL_TRUE, GL_TRUE});   // from the closing edge on
  Triangle(ccw, {GL_TRUE, GL_FALSE, GL_TRUE});  // v1 starts no boundary edge
  Triangle(ccw, {GL_FALSE, GL_FALSE, GL_FALSE});
  glBegin(GL_QUADS);  // two triangles, one reset
  glVertex2f(2, 2);
  glVertex2f(10, 2);
  glVertex2f(10, 10);
  glVertex2f(2, 10);
  glEnd();
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_POINT);
  Triangle(ccw, {GL_TRUE, GL_TRUE, GL_FALSE});  // front: filled
  Triangle(cw, {GL_TRUE, GL_FALSE, GL_TRUE});   // back: points
  const float r = GL_LINE_RESET_TOKEN, l = GL_LINE_TOKEN, p = GL_POINT_TOKEN;
  const std::vector<float> expected = {r,
                                       10,
                                       10,
                                       2,
                                       2,
                                       l,
                                       2,
                                       2,
                                       10,
                                       2,
                                       l,
                                       10,
                                       2,
                                       10,
                                       10,  // all edges
                                       r,
                                       10,
                                       10,
                                       2,
                                       2,
                                       l,
                                       2,
                                       2,
                                       10,
                                       2,  // v0 and v2's
                                       r,
                                       2,
                                       10,
                                       2,
                                       2,
                                       l,
                                       2,
                                       2,
                                       10,
                                       2,
                                       l,
                                       10,
                                       2,
                                       10,
                                       10,
                                       l,
                                       10,
                                       10,
                                       2,
                                       10,  // the quad
                                       GL_POLYGON_TOKEN,
                                       3,
                                       2,
                                       2,
                                       10,
                                       2,
                                       10,
                                       10,  // filled
                                       p,
                                       2,
                                       2,
                                       p,
                                       10,
                                       2};
  const GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, static_cast<GLint>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(fb[i], expected[i]) << i;
  EXPECT_EQ(fb[n], -7.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.12: clipping makes the edge along the plane a boundary edge; a clipped
// polygon's edges go from its first vertex on.
// §3.4.2, §3.5.4: in LINE mode the stipple restarts with each polygon, so
// each triangle of one glBegin(GL_TRIANGLES) opens with a reset token.
TEST_F(RenderMode, FeedbackLineModeResetsPerPolygon) {
  std::array<GLfloat, 64> fb;
  fb.fill(-7.0f);
  glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_2D, fb.data());
  glRenderMode(GL_FEEDBACK);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);
  for (float x : {2.0f, 12.0f}) {
    glVertex2f(x, 2);
    glVertex2f(x + 8, 2);
    glVertex2f(x + 8, 10);
  }
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 30);  // 6 lines of 5 values
  const float r = GL_LINE_RESET_TOKEN, l = GL_LINE_TOKEN;
  const std::array<float, 6> tokens = {r, l, l, r, l, l};
  for (size_t i = 0; i < tokens.size(); ++i) EXPECT_EQ(fb[5 * i], tokens[i]) << i;
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(RenderMode, FeedbackClippedUnfilledPolygon) {
  std::array<GLfloat, 64> fb;
  fb.fill(-7.0f);
  glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_2D, fb.data());
  glRenderMode(GL_FEEDBACK);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  Triangle({8, 2, 24, 2, 8, 10}, {GL_TRUE, GL_TRUE, GL_FALSE});  // clipped at x = 16
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  Triangle({8, 2, 24, 2, 8, 10}, {GL_FALSE, GL_TRUE, GL_TRUE});
  const float r = GL_LINE_RESET_TOKEN, l = GL_LINE_TOKEN, p = GL_POINT_TOKEN;
  const std::vector<float> expected = {r, 8, 2,  16, 2,  l, 16, 2,  16, 6, l, 16,
                                       6, 8, 10, p,  16, 2, p,  16, 6,  p, 8, 10};
  const GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, static_cast<GLint>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(fb[i], expected[i], 1e-4) << i;
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §5.2: selection comes before polygon mode: an unfilled polygon hits with
// the depths of its vertices, whatever its edge flags.
TEST_F(RenderMode, UnfilledPolygonsHit) {
  std::array<GLuint, 16> sel;
  sel.fill(0xdeadbeef);
  glSelectBuffer(static_cast<GLsizei>(sel.size()), sel.data());
  glRenderMode(GL_SELECT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glPushName(1);
  glBegin(GL_TRIANGLES);
  glEdgeFlag(GL_FALSE);
  glVertex3f(2, 2, 0.5f);  // window z 0.25
  glVertex3f(10, 2, 0.0f);
  glVertex3f(10, 10, -0.5f);  // window z 0.75
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glLoadName(2);
  Quad(2, 2, 6, 6, 0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_HIT_DEPTH(sel[1], 0.25);
  EXPECT_HIT_DEPTH(sel[2], 0.75);
  EXPECT_EQ(sel[3], 1u);
  EXPECT_EQ(sel[4], 1u);
  EXPECT_HIT_DEPTH(sel[5], 0.5);
  EXPECT_HIT_DEPTH(sel[6], 0.5);
  EXPECT_EQ(sel[7], 2u);
  EXPECT_EQ(sel[8], 0xdeadbeefu);
}

// §5.4: the name commands and PassThrough are compiled; RenderMode, SelectBuffer
// and FeedbackBuffer execute at once.
TEST_F(RenderMode, DisplayLists) {
  std::array<GLfloat, 8> fb;
  fb.fill(-7.0f);
  std::array<GLuint, 8> sel;
  sel.fill(0);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glFeedbackBuffer(static_cast<GLsizei>(fb.size()), GL_2D, fb.data());
  glSelectBuffer(static_cast<GLsizei>(sel.size()), sel.data());
  glRenderMode(GL_FEEDBACK);
  glPassThrough(3.0f);
  glRenderMode(GL_SELECT);
  glPushName(11);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_RENDER_MODE), GL_SELECT);
  EXPECT_EQ(fb[0], -7.0f);  // the pass-through was compiled, not executed
  glCallList(list);         // in SELECT: PassThrough does nothing, PushName pushes
  EXPECT_EQ(GetInt(GL_NAME_STACK_DEPTH), 1);
  glRenderMode(GL_FEEDBACK);
  glCallList(list);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(fb[0], static_cast<GLfloat>(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[1], 3.0f);
}

}  // namespace
}  // namespace utahgl_test
