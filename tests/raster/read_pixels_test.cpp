// glReadPixels (§4.3.2): pack layouts, type conversions as Mesa produces them,
// and memory outside the framebuffer's pixels left untouched.
#include "framebuffer/read_pixels.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "raster/test_framebuffer.h"

namespace utahgl {
namespace {

using testing::TestFramebuffer;

constexpr uint8_t kSentinel = 0xab;

// Pixel (x, y) holds R = 16 y + x, G = 255 - R, B = x, A = 200 (for RGBA8).
void fill_pattern(TestFramebuffer& t) {
  const FormatLayout l = layout(t.fb.color.format);
  for (int y = 0; y < t.fb.height; ++y) {
    for (int x = 0; x < t.fb.width; ++x) {
      uint8_t* p = pixel_address(t.fb.color, x, y);
      const int c[4] = {16 * y + x, 255 - (16 * y + x), x, 200};
      for (int k = 0; k < 4; ++k) {
        if (l.offset[k] >= 0) p[l.offset[k]] = static_cast<uint8_t>(c[k]);
      }
    }
  }
}

TEST(ReadPixelsTest, PacksWithAlignmentRowLengthAndSkips) {
  TestFramebuffer t(8, 8);
  fill_pattern(t);
  t.ctx.pack.alignment = 8;
  t.ctx.pack.row_length = 5;
  t.ctx.pack.skip_pixels = 1;
  t.ctx.pack.skip_rows = 2;
  // RGB bytes: a row is 5 * 3 = 15 bytes, padded to 16.
  std::vector<uint8_t> out(16 * 5, kSentinel);
  read_pixels(t.ctx, 2, 3, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  for (size_t i = 0; i < out.size(); ++i) {
    const int row = static_cast<int>(i / 16), column = static_cast<int>(i % 16) / 3;
    const int component = static_cast<int>(i % 16) % 3;
    const bool written = row >= 2 && row < 4 && column >= 1 && column < 4 && i % 16 < 15;
    if (!written) {
      ASSERT_EQ(out[i], kSentinel) << i;
      continue;
    }
    const int x = 2 + column - 1, y = 3 + row - 2;
    const uint8_t expected[3] = {static_cast<uint8_t>(16 * y + x),
                                 static_cast<uint8_t>(255 - (16 * y + x)), static_cast<uint8_t>(x)};
    ASSERT_EQ(out[i], expected[component]) << i;
  }
}

TEST(ReadPixelsTest, OddAlignmentsPadEachRow) {
  TestFramebuffer t(8, 8);
  fill_pattern(t);
  for (int alignment : {1, 2, 4, 8}) {
    t.ctx.pack.alignment = alignment;
    // 3 groups of 1 byte: rows take 3 bytes rounded up to the alignment.
    const int stride = (3 + alignment - 1) / alignment * alignment;
    std::vector<uint8_t> out(stride * 3, kSentinel);
    read_pixels(t.ctx, 1, 1, 3, 3, GL_RED, GL_UNSIGNED_BYTE, out.data());
    for (int row = 0; row < 3; ++row) {
      for (int i = 0; i < stride; ++i) {
        const uint8_t expected = i < 3 ? static_cast<uint8_t>(16 * (1 + row) + 1 + i) : kSentinel;
        ASSERT_EQ(out[row * stride + i], expected) << "alignment " << alignment;
      }
    }
  }
}

TEST(ReadPixelsTest, PixelsOutsideTheFramebufferAreNotWritten) {
  TestFramebuffer t(4, 4);
  fill_pattern(t);
  t.ctx.pack.alignment = 1;
  std::vector<uint8_t> out(6 * 6 * 4, kSentinel);
  read_pixels(t.ctx, -1, -2, 6, 6, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column < 6; ++column) {
      const int x = column - 1, y = row - 2;
      const uint8_t* g = &out[(row * 6 + column) * 4];
      if (x < 0 || x >= 4 || y < 0 || y >= 4) {
        for (int k = 0; k < 4; ++k) ASSERT_EQ(g[k], kSentinel);
      } else {
        ASSERT_EQ(g[0], 16 * y + x);
        ASSERT_EQ(g[3], 200);
      }
    }
  }
  // Entirely outside: nothing at all.
  std::vector<uint8_t> none(16, kSentinel);
  read_pixels(t.ctx, 10, 10, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, none.data());
  for (uint8_t b : none) ASSERT_EQ(b, kSentinel);
}

// Conversions of an 8-bit component, as measured on Mesa 22.3.
TEST(ReadPixelsTest, ColourConvertsToEveryType) {
  TestFramebuffer t(8, 1);
  for (int x = 0; x < 8; ++x)
    pixel_address(t.fb.color, x, 0)[0] = static_cast<uint8_t>(x == 7 ? 255 : x);
  t.ctx.pack.alignment = 1;
  GLbyte b[8];
  GLshort s[8];
  GLushort us[8];
  GLint i[8];
  GLuint ui[8];
  GLfloat f[8];
  read_pixels(t.ctx, 0, 0, 8, 1, GL_RED, GL_BYTE, b);
  read_pixels(t.ctx, 0, 0, 8, 1, GL_RED, GL_SHORT, s);
  read_pixels(t.ctx, 0, 0, 8, 1, GL_RED, GL_UNSIGNED_SHORT, us);
  read_pixels(t.ctx, 0, 0, 8, 1, GL_RED, GL_INT, i);
  read_pixels(t.ctx, 0, 0, 8, 1, GL_RED, GL_UNSIGNED_INT, ui);
  read_pixels(t.ctx, 0, 0, 8, 1, GL_RED, GL_FLOAT, f);
  EXPECT_EQ(b[3], 1);
  EXPECT_EQ(s[1], 128);
  EXPECT_EQ(s[3], 385);
  EXPECT_EQ(us[3], 771);
  EXPECT_EQ(i[1], 8421504);
  EXPECT_EQ(ui[3], 50529027u);
  EXPECT_EQ(b[7], 127);
  EXPECT_EQ(s[7], 32767);
  EXPECT_EQ(i[7], 2147483647);
  EXPECT_EQ(ui[7], 0xffffffffu);
  EXPECT_EQ(f[7], 1.0f);
  EXPECT_EQ(f[3], 3 * (1.0f / 255.0f));
}

TEST(ReadPixelsTest, SwapBytesReversesEachElement) {
  TestFramebuffer t(1, 1);
  pixel_address(t.fb.color, 0, 0)[0] = 3;  // as GL_SHORT: 0x0181
  t.ctx.pack.swap_bytes = true;
  uint8_t s[2];
  read_pixels(t.ctx, 0, 0, 1, 1, GL_RED, GL_SHORT, s);
  EXPECT_EQ(s[0], 0x01);
  EXPECT_EQ(s[1], 0x81);
  uint8_t f[4], expected[4];
  read_pixels(t.ctx, 0, 0, 1, 1, GL_RED, GL_FLOAT, f);
  const float value = 3 * (1.0f / 255.0f);
  std::memcpy(expected, &value, 4);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(f[k], expected[3 - k]);
}

TEST(ReadPixelsTest, LuminanceIsTheClampedSumOfRgb) {
  TestFramebuffer t(2, 1);
  uint8_t* p0 = pixel_address(t.fb.color, 0, 0);
  uint8_t* p1 = pixel_address(t.fb.color, 1, 0);
  p0[0] = 8, p0[1] = 5, p0[2] = 4, p0[3] = 99;
  p1[0] = 200, p1[1] = 100, p1[2] = 0, p1[3] = 1;
  t.ctx.pack.alignment = 1;
  GLubyte la[4];
  read_pixels(t.ctx, 0, 0, 2, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
  EXPECT_EQ(la[0], 17);
  EXPECT_EQ(la[1], 99);
  EXPECT_EQ(la[2], 255);
  EXPECT_EQ(la[3], 1);
  GLuint l[2];
  read_pixels(t.ctx, 0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_INT, l);
  EXPECT_EQ(l[1], 0xffffffffu);  // saturates (Mesa's float path overflows to 0)
}

TEST(ReadPixelsTest, MissingAlphaReadsAsOne) {
  TestFramebuffer t(1, 1, ColorFormat::kBGR8);
  GLubyte rgba[4];
  read_pixels(t.ctx, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ(rgba[3], 255);
}

TEST(ReadPixelsTest, BgraFromAnRgbaBufferSwizzles) {
  TestFramebuffer t(1, 1);
  fill_pattern(t);
  pixel_address(t.fb.color, 0, 0)[2] = 77;
  GLubyte bgra[4];
  read_pixels(t.ctx, 0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
  EXPECT_EQ(bgra[0], 77);
  EXPECT_EQ(bgra[1], 255);
  EXPECT_EQ(bgra[2], 0);
  EXPECT_EQ(bgra[3], 200);
}

// Depth conversions of a 24-bit buffer, as measured on Mesa 22.3.
TEST(ReadPixelsTest, DepthConvertsAsMesa) {
  TestFramebuffer t(3, 1);
  t.fb.depth.data = {0x800000, 0x4ccccc, 0xffffff};
  t.ctx.pack.alignment = 1;
  GLuint ui[3];
  GLushort us[3];
  GLshort s[3];
  GLint i[3];
  GLubyte ub[3];
  GLbyte b[3];
  GLfloat f[3];
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_SHORT, s);
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_INT, i);
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, ub);
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_BYTE, b);
  read_pixels(t.ctx, 0, 0, 3, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
  EXPECT_EQ(ui[0], 0x80000080u);
  EXPECT_EQ(ui[1], 0x4ccccc4cu);
  EXPECT_EQ(ui[2], 0xffffffffu);
  EXPECT_EQ(us[0], 32768);
  EXPECT_EQ(us[1], 19660);
  EXPECT_EQ(s[0], 16383);
  EXPECT_EQ(s[1], 9829);
  EXPECT_EQ(i[0], 1073741951);
  EXPECT_EQ(ub[0], 127);
  EXPECT_EQ(b[1], 37);
  EXPECT_EQ(f[0], 0.5000000596f);
  EXPECT_EQ(f[2], 1.0f);
}

}  // namespace
}  // namespace utahgl
