// EXT_abgr: ABGR_EXT, a colour format of four components in the order A, B, G, R, wherever
// RGBA is accepted (DrawPixels, ReadPixels, TexImage, TexSubImage, GetTexImage), also with the
// four-component packed types (EXT_packed_pixels lets ABGR_EXT take them).
#include <GL/gl.h>

#include <array>
#include <cstdint>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiAbgr = GLTest;

TEST_F(ApiAbgr, DrawPixelsTakesAlphaBlueGreenRed) {
  const uint8_t abgr[4] = {40, 30, 20, 10};  // A, B, G, R
  glWindowPos2i(3, 4);
  glDrawPixels(1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE, abgr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(Pixel(3, 4), (std::array<uint8_t, 4>{10, 20, 30, 40}));
}

TEST_F(ApiAbgr, ReadPixelsWritesAlphaBlueGreenRed) {
  glClearColor(10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 40 / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  uint8_t out[4] = {};
  glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE, out);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ((std::array<uint8_t, 4>{out[0], out[1], out[2], out[3]}),
            (std::array<uint8_t, 4>{40, 30, 20, 10}));
  // UNSIGNED_INT_8_8_8_8 puts the first component (A) in the highest byte.
  GLuint packed = 0;
  glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_INT_8_8_8_8, &packed);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(packed, 0x281E140Au);
  // Three-component packed types still want RGB (§3.6.4).
  glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE_3_3_2, &packed);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

TEST_F(ApiAbgr, TextureImagesTakeAndGiveAbgr) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const uint8_t abgr[4] = {200, 150, 100, 50};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_ABGR_EXT, GL_UNSIGNED_BYTE, abgr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  uint8_t rgba[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ((std::array<uint8_t, 4>{rgba[0], rgba[1], rgba[2], rgba[3]}),
            (std::array<uint8_t, 4>{50, 100, 150, 200}));
  const uint8_t sub[4] = {1, 2, 3, 4};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE, sub);
  uint8_t back[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_ABGR_EXT, GL_UNSIGNED_BYTE, back);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ((std::array<uint8_t, 4>{back[0], back[1], back[2], back[3]}),
            (std::array<uint8_t, 4>{1, 2, 3, 4}));
  glDeleteTextures(1, &tex);
}

}  // namespace
}  // namespace utahgl_test
