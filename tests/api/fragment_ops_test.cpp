// The state of the scissor test (§4.1.2), alpha test (§4.1.4), blending
// (§4.1.7), logic op (§4.1.10) and fog (§3.10) through the public API:
// defaults (tables 6.9, 6.15), errors, display lists and attribute groups.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

class FragmentOps : public GLTest {};

std::array<GLint, 4> Ints(GLenum pname) {
  std::array<GLint, 4> v{-7, -7, -7, -7};
  glGetIntegerv(pname, v.data());
  return v;
}

GLint Int(GLenum pname) { return Ints(pname)[0]; }

std::array<GLfloat, 4> Floats(GLenum pname) {
  std::array<GLfloat, 4> v{-7, -7, -7, -7};
  glGetFloatv(pname, v.data());
  return v;
}

GLfloat Float(GLenum pname) { return Floats(pname)[0]; }

TEST_F(FragmentOps, Defaults) {
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{0, 0, kWidth, kHeight}));
  for (GLenum cap : {GL_SCISSOR_TEST, GL_ALPHA_TEST, GL_BLEND, GL_COLOR_LOGIC_OP, GL_FOG}) {
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE) << cap;
  }
  EXPECT_EQ(Int(GL_ALPHA_TEST_FUNC), GL_ALWAYS);
  EXPECT_EQ(Float(GL_ALPHA_TEST_REF), 0.0f);
  EXPECT_EQ(Int(GL_BLEND_SRC), GL_ONE);
  EXPECT_EQ(Int(GL_BLEND_DST), GL_ZERO);
  EXPECT_EQ(Int(GL_BLEND_SRC_RGB), GL_ONE);
  EXPECT_EQ(Int(GL_BLEND_DST_RGB), GL_ZERO);
  EXPECT_EQ(Int(GL_BLEND_SRC_ALPHA), GL_ONE);
  EXPECT_EQ(Int(GL_BLEND_DST_ALPHA), GL_ZERO);
  EXPECT_EQ(Int(GL_BLEND_EQUATION), GL_FUNC_ADD);
  EXPECT_EQ(Floats(GL_BLEND_COLOR), (std::array<GLfloat, 4>{0, 0, 0, 0}));
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_COPY);
  EXPECT_EQ(Int(GL_FOG_MODE), GL_EXP);
  EXPECT_EQ(Float(GL_FOG_DENSITY), 1.0f);
  EXPECT_EQ(Float(GL_FOG_START), 0.0f);
  EXPECT_EQ(Float(GL_FOG_END), 1.0f);
  EXPECT_EQ(Float(GL_FOG_INDEX), 0.0f);
  EXPECT_EQ(Floats(GL_FOG_COLOR), (std::array<GLfloat, 4>{0, 0, 0, 0}));
  EXPECT_EQ(Int(GL_FOG_COORDINATE_SOURCE), GL_FRAGMENT_DEPTH);
  EXPECT_EQ(Float(GL_CURRENT_FOG_COORDINATE), 0.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(FragmentOps, SettersAndClamps) {
  glScissor(-3, 4, 5, 6);
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{-3, 4, 5, 6}));
  glAlphaFunc(GL_GEQUAL, 1.5f);
  EXPECT_EQ(Int(GL_ALPHA_TEST_FUNC), GL_GEQUAL);
  EXPECT_EQ(Float(GL_ALPHA_TEST_REF), 1.0f);
  glAlphaFunc(GL_LESS, -2.0f);
  EXPECT_EQ(Float(GL_ALPHA_TEST_REF), 0.0f);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_CONSTANT_ALPHA);
  EXPECT_EQ(Int(GL_BLEND_SRC_ALPHA), GL_SRC_ALPHA_SATURATE);
  EXPECT_EQ(Int(GL_BLEND_DST_ALPHA), GL_ONE_MINUS_CONSTANT_ALPHA);
  glBlendFuncSeparate(GL_SRC_COLOR, GL_DST_COLOR, GL_CONSTANT_COLOR, GL_ONE_MINUS_DST_ALPHA);
  EXPECT_EQ(Int(GL_BLEND_SRC), GL_SRC_COLOR);
  EXPECT_EQ(Int(GL_BLEND_DST_RGB), GL_DST_COLOR);
  EXPECT_EQ(Int(GL_BLEND_SRC_ALPHA), GL_CONSTANT_COLOR);
  EXPECT_EQ(Int(GL_BLEND_DST_ALPHA), GL_ONE_MINUS_DST_ALPHA);
  glBlendEquation(GL_MAX);
  EXPECT_EQ(Int(GL_BLEND_EQUATION), GL_MAX);
  glBlendColor(-1.0f, 0.25f, 2.0f, 0.5f);
  EXPECT_EQ(Floats(GL_BLEND_COLOR), (std::array<GLfloat, 4>{0.0f, 0.25f, 1.0f, 0.5f}));
  glLogicOp(GL_NAND);
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_NAND);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_DENSITY, 0.0f);
  glFogf(GL_FOG_START, -2.0f);
  glFogf(GL_FOG_END, 9.0f);
  glFogi(GL_FOG_INDEX, 3);
  const GLint colour[4] = {0x7fffffff, 0, -0x7fffffff - 1, 0x3fffffff};
  glFogiv(GL_FOG_COLOR, colour);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  glFogCoordd(4.5);
  EXPECT_EQ(Int(GL_FOG_MODE), GL_LINEAR);
  EXPECT_EQ(Float(GL_FOG_DENSITY), 0.0f);
  EXPECT_EQ(Float(GL_FOG_START), -2.0f);
  EXPECT_EQ(Float(GL_FOG_END), 9.0f);
  EXPECT_EQ(Float(GL_FOG_INDEX), 3.0f);
  const std::array<GLfloat, 4> fog = Floats(GL_FOG_COLOR);
  EXPECT_FLOAT_EQ(fog[0], 1.0f);
  EXPECT_NEAR(fog[1], 0.0f, 1e-9);  // (2 * 0 + 1) / (2^32 - 1)
  EXPECT_FLOAT_EQ(fog[2], 0.0f);    // -1 clamped
  EXPECT_NEAR(fog[3], 0.5f, 1e-6);
  EXPECT_EQ(Int(GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE);
  EXPECT_EQ(Float(GL_CURRENT_FOG_COORDINATE), 4.5f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(FragmentOps, ErrorsLeaveTheStateAlone) {
  glScissor(1, 2, 3, 4);
  glScissor(0, 0, -1, 4);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glScissor(0, 0, 4, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{1, 2, 3, 4}));
  glAlphaFunc(GL_ZERO, 0.5f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(Float(GL_ALPHA_TEST_REF), 0.0f);
  glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);  // a source factor only
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_FUNC_ADD);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(Int(GL_BLEND_DST), GL_ZERO);
  EXPECT_EQ(Int(GL_BLEND_SRC_ALPHA), GL_ONE);
  glBlendEquation(GL_ONE);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(Int(GL_BLEND_EQUATION), GL_FUNC_ADD);
  glLogicOp(GL_CLEAR - 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glLogicOp(GL_SET + 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_COPY);
  glFogi(GL_FOG_MODE, GL_EXP + 5);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glFogf(GL_FOG_DENSITY, -0.5f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_MODE);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glFogf(GL_FOG_HINT, 1.0f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(Int(GL_FOG_MODE), GL_EXP);
  EXPECT_EQ(Float(GL_FOG_DENSITY), 1.0f);
  EXPECT_EQ(Int(GL_FOG_COORDINATE_SOURCE), GL_FRAGMENT_DEPTH);
}

TEST_F(FragmentOps, OnlyTheFogCoordinateIsAllowedBetweenBeginAndEnd) {
  glBegin(GL_POINTS);
  glScissor(0, 0, 1, 1);
  glAlphaFunc(GL_LESS, 0.5f);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendColor(1, 1, 1, 1);
  glBlendEquation(GL_MIN);
  glLogicOp(GL_XOR);
  glFogf(GL_FOG_START, 3.0f);
  glFogCoordf(2.0f);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{0, 0, kWidth, kHeight}));
  EXPECT_EQ(Int(GL_BLEND_SRC), GL_ONE);
  EXPECT_EQ(Int(GL_BLEND_DST), GL_ZERO);
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_COPY);
  EXPECT_EQ(Float(GL_FOG_START), 0.0f);
  EXPECT_EQ(Float(GL_CURRENT_FOG_COORDINATE), 2.0f);
}

TEST_F(FragmentOps, CommandsCompileIntoLists) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glScissor(1, 2, 3, 4);
  glAlphaFunc(GL_GREATER, 0.25f);
  glBlendFuncSeparate(GL_DST_ALPHA, GL_ONE, GL_ZERO, GL_SRC_COLOR);
  glBlendEquation(GL_FUNC_SUBTRACT);
  glBlendColor(0.5f, 0.5f, 0.5f, 0.5f);
  glLogicOp(GL_OR);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogCoordf(7.0f);
  glEndList();
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{0, 0, kWidth, kHeight}));
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_COPY);
  EXPECT_EQ(Float(GL_CURRENT_FOG_COORDINATE), 0.0f);
  glCallList(list);
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{1, 2, 3, 4}));
  EXPECT_EQ(Int(GL_ALPHA_TEST_FUNC), GL_GREATER);
  EXPECT_EQ(Float(GL_ALPHA_TEST_REF), 0.25f);
  EXPECT_EQ(Int(GL_BLEND_SRC_RGB), GL_DST_ALPHA);
  EXPECT_EQ(Int(GL_BLEND_DST_ALPHA), GL_SRC_COLOR);
  EXPECT_EQ(Int(GL_BLEND_EQUATION), GL_FUNC_SUBTRACT);
  EXPECT_EQ(Float(GL_BLEND_COLOR), 0.5f);
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_OR);
  EXPECT_EQ(Int(GL_FOG_MODE), GL_EXP2);
  EXPECT_EQ(Float(GL_CURRENT_FOG_COORDINATE), 7.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glDeleteLists(list, 1);
}

TEST_F(FragmentOps, AttributeGroupsSaveTheirState) {
  glPushAttrib(GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT | GL_FOG_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 1, 1, 1);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_NEVER, 1.0f);
  glEnable(GL_FOG);
  glFogf(GL_FOG_END, 5.0f);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GL_FALSE);
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{0, 0, kWidth, kHeight}));
  EXPECT_EQ(glIsEnabled(GL_BLEND), GL_FALSE);
  EXPECT_EQ(Int(GL_BLEND_DST), GL_ZERO);
  EXPECT_EQ(glIsEnabled(GL_COLOR_LOGIC_OP), GL_FALSE);
  EXPECT_EQ(Int(GL_LOGIC_OP_MODE), GL_COPY);
  EXPECT_EQ(glIsEnabled(GL_ALPHA_TEST), GL_FALSE);
  EXPECT_EQ(Int(GL_ALPHA_TEST_FUNC), GL_ALWAYS);
  EXPECT_EQ(glIsEnabled(GL_FOG), GL_FALSE);
  EXPECT_EQ(Float(GL_FOG_END), 1.0f);
  // ENABLE_BIT holds the enables only.
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_SCISSOR_TEST);
  glEnable(GL_FOG);
  glScissor(2, 2, 2, 2);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_SCISSOR_TEST), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_FOG), GL_FALSE);
  EXPECT_EQ(Ints(GL_SCISSOR_BOX), (std::array<GLint, 4>{2, 2, 2, 2}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §4.1.10, table 6.21: INDEX_LOGIC_OP (GL 1.0's LOGIC_OP) is a capability of
// its own, off by default, in ENABLE_BIT and COLOR_BUFFER_BIT, queryable; in
// RGBA mode it is state only and leaves the colours alone.
TEST_F(FragmentOps, IndexLogicOpIsACapability) {
  EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_FALSE);
  glEnable(GL_LOGIC_OP);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_COLOR_LOGIC_OP), GL_FALSE);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_INDEX_LOGIC_OP, &b);
  EXPECT_EQ(b, GL_TRUE);
  for (GLbitfield bit : {GLbitfield{GL_ENABLE_BIT}, GLbitfield{GL_COLOR_BUFFER_BIT}}) {
    glPushAttrib(bit);
    glDisable(GL_INDEX_LOGIC_OP);
    EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_FALSE);
    glPopAttrib();
    EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_TRUE) << bit;
  }
  // A list compiles it; RGBA drawing ignores it (XOR with white would show).
  glDisable(GL_INDEX_LOGIC_OP);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(GL_INDEX_LOGIC_OP);
  glEndList();
  EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_FALSE);
  glCallList(list);
  EXPECT_EQ(glIsEnabled(GL_INDEX_LOGIC_OP), GL_TRUE);
  glLogicOp(GL_XOR);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);
  glFinish();
  EXPECT_EQ(Pixel(kWidth / 2, kHeight / 2), (std::array<uint8_t, 4>{255, 0, 0, 255}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glDeleteLists(list, 1);
}

TEST_F(FragmentOps, ScissoredClearAndFogCoordinatePerVertex) {
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(4, 4, 8, 8);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(Pixel(4, 4)[0], 255);
  EXPECT_EQ(Pixel(11, 11)[0], 255);
  EXPECT_EQ(Pixel(12, 11)[0], 0);
  EXPECT_EQ(Pixel(3, 4)[0], 0);
  glDisable(GL_SCISSOR_TEST);
  // A quad whose left vertices are fully fogged (c = end) and right ones clear (c = start).
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 1.0f);
  const GLfloat green[4] = {0, 1, 0, 1};
  glFogfv(GL_FOG_COLOR, green);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  glColor3f(1, 0, 0);
  glBegin(GL_QUADS);
  glFogCoordf(1.0f);
  glVertex2f(-1, -1);
  glFogCoordf(0.0f);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glFogCoordf(1.0f);
  glVertex2f(-1, 1);
  glEnd();
  EXPECT_LE(Pixel(0, 16)[0], 8);
  EXPECT_GE(Pixel(0, 16)[1], 247);
  EXPECT_GE(Pixel(31, 16)[0], 247);
  EXPECT_LE(Pixel(31, 16)[1], 8);
  EXPECT_NEAR(Pixel(16, 16)[0], 132, 2);  // (16.5 / 32) * 255
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_TRUE(GuardIntact());
}

TEST_F(FragmentOps, FogCoordinateArray) {
  const GLfloat coords[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  glFogCoordPointer(GL_INT, 0, coords);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glFogCoordPointer(GL_FLOAT, -4, coords);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glFogCoordPointer(GL_FLOAT, 4, coords);
  EXPECT_EQ(Int(GL_FOG_COORDINATE_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(Int(GL_FOG_COORDINATE_ARRAY_STRIDE), 4);
  EXPECT_EQ(Int(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING), 0);
  void* p = nullptr;
  glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &p);
  EXPECT_EQ(p, coords);
  EXPECT_EQ(glIsEnabled(GL_FOG_COORDINATE_ARRAY), GL_FALSE);
  glEnableClientState(GL_FOG_COORDINATE_ARRAY);
  EXPECT_EQ(glIsEnabled(GL_FOG_COORDINATE_ARRAY), GL_TRUE);
  // The quad of ScissoredClearAndFogCoordinatePerVertex, its fog coordinates from the array.
  const GLfloat corners[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
  glVertexPointer(2, GL_FLOAT, 0, corners);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 1.0f);
  const GLfloat green[4] = {0, 1, 0, 1};
  glFogfv(GL_FOG_COLOR, green);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  glColor3f(1, 0, 0);
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_LE(Pixel(0, 16)[0], 8);
  EXPECT_GE(Pixel(31, 16)[0], 247);
  EXPECT_NEAR(Pixel(16, 16)[0], 132, 2);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test
