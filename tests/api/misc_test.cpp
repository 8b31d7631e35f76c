// glGetString (§6.1.11), commands without a current context, and the simple
// state commands of §2.11.1, §3.5.1, §4.1.5 and §4.2.
#include <GL/osmesa.h>

#include <cctype>
#include <cstring>
#include <string>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiMisc = GLTest;

// §6.1.11: VERSION begins "<major>.<minor>", then optional release and vendor text.
TEST_F(ApiMisc, GetString) {
  const auto* vendor = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  ASSERT_NE(vendor, nullptr);
  ASSERT_NE(renderer, nullptr);
  ASSERT_NE(version, nullptr);
  ASSERT_NE(extensions, nullptr);
  EXPECT_NE(std::strstr(vendor, "utahgl"), nullptr) << vendor;
  EXPECT_NE(std::strstr(renderer, "utahgl"), nullptr) << renderer;
  ASSERT_GE(std::strlen(version), 3u);
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(version[0]))) << version;
  EXPECT_EQ(version[1], '.') << version;
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(version[2]))) << version;
  EXPECT_EQ(version[0], '1') << "a GL 1.x implementation: " << version;
  // After "major.minor" comes the end, ".release" or a space.
  EXPECT_TRUE(version[3] == '\0' || version[3] == '.' || version[3] == ' ') << version;
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Commands with no current context are ignored (as in Mesa): no crash, no
// state change to any context, nothing written anywhere.
TEST_F(ApiMisc, CommandsWithoutACurrentContextAreIgnored) {
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const Snapshot before = TakeSnapshot();
  const std::vector<uint8_t> pixels_before = buffer_;
  ASSERT_GL_ERROR(GL_NO_ERROR);

  ASSERT_EQ(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0), GL_TRUE);
  ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 2, 3);
  glPushMatrix();
  glPopMatrix();
  glPopMatrix();
  glViewport(0, 0, -1, -1);
  glColor3f(0, 0, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  glRectf(-1, -1, 1, 1);
  glEnd();
  const float v[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_AMBIENT, v);
  glMaterialfv(GL_FRONT, GL_AMBIENT, v);
  glFlush();
  glFinish();
  GLint i = 42;
  glGetIntegerv(GL_VIEWPORT, &i);
  EXPECT_EQ(i, 42);
  float f = 42.0f;
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, &f);
  EXPECT_EQ(f, 42.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_VERSION), nullptr);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_FALSE);
  uint8_t px[4] = {9, 9, 9, 9};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 9);

  ASSERT_EQ(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_TRUE(SameState(before, TakeSnapshot()));
  glFinish();
  EXPECT_EQ(buffer_, pixels_before);
}

// §2.11.1: the viewport and depth range; DepthRange clamps to [0, 1].
TEST_F(ApiMisc, ViewportAndDepthRange) {
  glViewport(-5, 7, 100, 3);
  EXPECT_EQ(GetInts(GL_VIEWPORT, 4), (std::vector<GLint>{-5, 7, 100, 3}));
  glDepthRange(0.25, 0.75);
  EXPECT_EQ(GetFloats(GL_DEPTH_RANGE, 2), (std::vector<float>{0.25f, 0.75f}));
  glDepthRange(-1.0, 2.0);
  EXPECT_EQ(GetFloats(GL_DEPTH_RANGE, 2), (std::vector<float>{0, 1}));
  glDepthRange(1.0, 0.0);  // reversed is allowed
  EXPECT_EQ(GetFloats(GL_DEPTH_RANGE, 2), (std::vector<float>{1, 0}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §4.2.3: clear values are clamped to [0, 1]; §4.2.2: the masks.
TEST_F(ApiMisc, ClearValuesAndMasks) {
  glClearColor(-1.0f, 0.5f, 2.0f, 0.25f);
  EXPECT_EQ(GetFloats(GL_COLOR_CLEAR_VALUE, 4), (std::vector<float>{0, 0.5f, 1, 0.25f}));
  glClearDepth(3.0);
  EXPECT_EQ(GetFloats(GL_DEPTH_CLEAR_VALUE, 1), (std::vector<float>{1}));
  glClearDepth(0.5);
  EXPECT_EQ(GetFloats(GL_DEPTH_CLEAR_VALUE, 1), (std::vector<float>{0.5f}));
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  GLboolean m[4] = {9, 9, 9, 9};
  glGetBooleanv(GL_COLOR_WRITEMASK, m);
  EXPECT_EQ(m[0], GL_TRUE);
  EXPECT_EQ(m[1], GL_FALSE);
  EXPECT_EQ(m[2], GL_TRUE);
  EXPECT_EQ(m[3], GL_FALSE);
  glDepthMask(GL_FALSE);
  EXPECT_EQ(GetInt(GL_DEPTH_WRITEMASK), GL_FALSE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §3.5.1, §4.1.5, §5.6 (hints), §4.3.1: the enum-valued state commands.
TEST_F(ApiMisc, EnumStateRoundTrips) {
  for (GLenum mode : {GL_FRONT, GL_FRONT_AND_BACK, GL_BACK}) {
    glCullFace(mode);
    EXPECT_EQ(GetInt(GL_CULL_FACE_MODE), static_cast<GLint>(mode));
  }
  glFrontFace(GL_CW);
  EXPECT_EQ(GetInt(GL_FRONT_FACE), GL_CW);
  for (GLenum f = GL_NEVER; f <= GL_ALWAYS; ++f) {
    glDepthFunc(f);
    EXPECT_EQ(GetInt(GL_DEPTH_FUNC), static_cast<GLint>(f));
  }
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
  EXPECT_EQ(GetInt(GL_PERSPECTIVE_CORRECTION_HINT), GL_NICEST);
  EXPECT_EQ(GetInt(GL_LINE_SMOOTH_HINT), GL_FASTEST);
  EXPECT_EQ(GetInt(GL_POINT_SMOOTH_HINT), GL_DONT_CARE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 17);
  glPixelStoref(GL_PACK_SKIP_PIXELS, 2.6f);  // §4.3.1: rounded
  glPixelStorei(GL_UNPACK_SWAP_BYTES, 5);    // booleans: non-zero is TRUE
  EXPECT_EQ(GetInt(GL_UNPACK_ALIGNMENT), 1);
  EXPECT_EQ(GetInt(GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(GetInt(GL_PACK_ROW_LENGTH), 17);
  EXPECT_EQ(GetInt(GL_PACK_SKIP_PIXELS), 3);
  EXPECT_EQ(GetInt(GL_UNPACK_SWAP_BYTES), GL_TRUE);
  glEnable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_DITHER);
  glEnable(GL_NORMALIZE);
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_NORMALIZE), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §4.3.2: ReadPixels returns what Clear wrote (RGBA, unsigned bytes).
TEST_F(ApiMisc, ReadPixelsAfterClear) {
  glDisable(GL_DITHER);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  uint8_t px[2 * 2 * 4] = {};
  glReadPixels(3, 5, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(px[i * 4 + 0], 51);
    EXPECT_EQ(px[i * 4 + 1], 102);
    EXPECT_EQ(px[i * 4 + 2], 153);
    EXPECT_EQ(px[i * 4 + 3], 204);
  }
}

}  // namespace
}  // namespace utahgl_test
