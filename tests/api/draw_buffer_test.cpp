// glDrawBuffer (§4.2.1) and glReadBuffer (§4.3.2) on OSMesa's single-buffered
// context: the buffers it has, the errors for those it lacks, NONE.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

constexpr int kW = 8, kH = 8;

class DrawBuffer : public GLTest {
 protected:
  DrawBuffer() : GLTest({.width = kW, .height = kH, .depth_bits = 16}) {}
  void SetUp() override {
    GLTest::SetUp();
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kW, 0, kH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  static void Rect(float z) {
    glBegin(GL_QUADS);
    glVertex3f(0, 0, z);
    glVertex3f(kW, 0, z);
    glVertex3f(kW, kH, z);
    glVertex3f(0, kH, z);
    glEnd();
  }
};

TEST_F(DrawBuffer, SingleBufferedDefaults) {
  EXPECT_EQ(GetInt(GL_DRAW_BUFFER), GL_FRONT);
  EXPECT_EQ(GetInt(GL_READ_BUFFER), GL_FRONT);
  EXPECT_EQ(GetInt(GL_DOUBLEBUFFER), GL_FALSE);
  EXPECT_EQ(GetInt(GL_AUX_BUFFERS), 0);
}

TEST_F(DrawBuffer, BuffersTheContextHas) {
  for (GLenum b : {GL_NONE, GL_FRONT_AND_BACK, GL_LEFT, GL_FRONT_LEFT, GL_FRONT}) {
    glDrawBuffer(b);
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(GetInt(GL_DRAW_BUFFER), static_cast<GLint>(b));
  }
  for (GLenum b : {GL_FRONT_AND_BACK, GL_LEFT, GL_FRONT_LEFT, GL_FRONT}) {
    glReadBuffer(b);
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(GetInt(GL_READ_BUFFER), static_cast<GLint>(b));
  }
}

TEST_F(DrawBuffer, ErrorsLeaveTheStateAlone) {
  // No back, right or auxiliary buffers: INVALID_OPERATION; not a buffer: INVALID_ENUM.
  for (GLenum b :
       {GL_BACK, GL_BACK_LEFT, GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_AUX0, GL_AUX3}) {
    glDrawBuffer(b);
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
    glReadBuffer(b);
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  }
  glDrawBuffer(GL_TEXTURE_2D);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glReadBuffer(GL_NONE);  // §4.3.2: NONE cannot be read
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBegin(GL_POINTS);
  glDrawBuffer(GL_NONE);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_DRAW_BUFFER), GL_FRONT);
  EXPECT_EQ(GetInt(GL_READ_BUFFER), GL_FRONT);
}

// §4.2.1: with NONE no colour is written, but the depth buffer still is.
TEST_F(DrawBuffer, NoneDiscardsColourWrites) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const std::vector<uint8_t> cleared = Image();
  glDrawBuffer(GL_NONE);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 0, 0);
  Rect(0.5f);  // window z 0.25
  EXPECT_EQ(Image(), cleared);
  glDrawBuffer(GL_FRONT);
  Rect(0.0f);  // behind what NONE drew: fails the depth test
  EXPECT_EQ(Image(), cleared);
  Rect(0.75f);
  EXPECT_EQ(Pixel(0, 0)[0], 255);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(DrawBuffer, Listed) {
  glNewList(1, GL_COMPILE);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_LEFT);
  glEndList();
  EXPECT_EQ(GetInt(GL_DRAW_BUFFER), GL_FRONT);
  glCallList(1);
  EXPECT_EQ(GetInt(GL_DRAW_BUFFER), GL_NONE);
  EXPECT_EQ(GetInt(GL_READ_BUFFER), GL_LEFT);
}

}  // namespace
}  // namespace utahgl_test
