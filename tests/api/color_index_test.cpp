// Colour index state in RGBA mode (§4.2.2-4.2.3): glClearIndex and
// glIndexMask set INDEX_CLEAR_VALUE and INDEX_WRITEMASK (table 6.21) and
// nothing else; errors, display lists and the COLOR_BUFFER_BIT group.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <limits>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ColorIndex = GLTest;

GLfloat Float(GLenum pname) {
  GLfloat v = -7.0f;
  glGetFloatv(pname, &v);
  return v;
}

TEST_F(ColorIndex, Defaults) {
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 0.0f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), -1);  // all ones
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ColorIndex, SetOnlyTheirState) {
  const Snapshot before = TakeSnapshot();
  glClearIndex(3.5f);
  glIndexMask(0x5a);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 3.5f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), 0x5a);
  glClearIndex(0.0f);
  glIndexMask(~0u);
  EXPECT_TRUE(SameState(before, TakeSnapshot()));
  // No index buffer: clearing the colour buffer still clears to the clear colour.
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(Pixel(3, 3), (std::array<uint8_t, 4>{0, 255, 0, 255}));
}

TEST_F(ColorIndex, BadValuesAreSurvivable) {
  glClearIndex(std::numeric_limits<float>::quiet_NaN());
  glClearIndex(std::numeric_limits<float>::infinity());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), std::numeric_limits<float>::infinity());
  GLint i = 0;
  glGetIntegerv(GL_INDEX_CLEAR_VALUE, &i);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glClearIndex(-2.0f);
  EXPECT_EQ(GetInt(GL_INDEX_CLEAR_VALUE), -2);
}

TEST_F(ColorIndex, InsideBeginEndIsAnErrorAndChangesNothing) {
  glBegin(GL_POINTS);
  glClearIndex(4.0f);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glIndexMask(3);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 0.0f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), -1);
}

// §5.4: both are compiled, not executed, in GL_COMPILE.
TEST_F(ColorIndex, DisplayLists) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glClearIndex(11.0f);
  glIndexMask(0x77);
  glEndList();
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 0.0f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), -1);
  glCallList(list);
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 11.0f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), 0x77);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.21: both belong to COLOR_BUFFER_BIT.
TEST_F(ColorIndex, AttributeGroup) {
  glClearIndex(7.0f);
  glIndexMask(0x12);
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glClearIndex(9.0f);
  glIndexMask(0x34);
  glPopAttrib();
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 7.0f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), 0x12);
  glPushAttrib(GL_ALL_ATTRIB_BITS & ~GL_COLOR_BUFFER_BIT);
  glClearIndex(9.0f);
  glIndexMask(0x34);
  glPopAttrib();
  EXPECT_EQ(Float(GL_INDEX_CLEAR_VALUE), 9.0f);
  EXPECT_EQ(GetInt(GL_INDEX_WRITEMASK), 0x34);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test
