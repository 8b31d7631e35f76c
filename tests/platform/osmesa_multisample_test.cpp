// utahgl's OSMESA_SAMPLES_UTAHGL (what utahglut's GLUT_MULTISAMPLE asks for): a
// 4-sample buffer whose resolution the caller's buffer holds after glFinish.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

OSMesaContext Create(int samples) {
  const int attribs[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_SAMPLES_UTAHGL, samples, 0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

TEST(OSMesaMultisample, OnlyFourSamples) {
  for (int samples : {1, 2, 8, -1}) EXPECT_EQ(Create(samples), nullptr) << samples;
  OSMesaContext none = Create(0);
  ASSERT_NE(none, nullptr);
  std::vector<uint8_t> buffer(16 * 16 * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(none, buffer.data(), GL_UNSIGNED_BYTE, 16, 16));
  GLint samples = -1;
  glGetIntegerv(GL_SAMPLES, &samples);
  EXPECT_EQ(samples, 0);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(none);
}

TEST(OSMesaMultisample, BufferHoldsTheResolution) {
  OSMesaContext ctx = Create(4);
  ASSERT_NE(ctx, nullptr);
  std::vector<uint8_t> buffer(32 * 32 * 4, 7);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 32, 32));
  GLint value = -1;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &value);
  EXPECT_EQ(value, 1);
  glGetIntegerv(GL_SAMPLES, &value);
  EXPECT_EQ(value, 4);
  glFinish();
  EXPECT_EQ(buffer[0], 7);  // the samples started as the buffer's pixels
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 32, 0, 32, -1, 1);
  glColor3f(1, 1, 1);
  glRectf(0, 0, 10.5f, 32);  // x < 10.5 covers samples 0 and 2 of column 10
  glFinish();
  const auto red = [&](int x, int y) { return buffer[(y * 32 + x) * 4]; };
  EXPECT_EQ(red(9, 3), 255);
  EXPECT_EQ(red(10, 3), 128);
  EXPECT_EQ(red(11, 3), 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace
