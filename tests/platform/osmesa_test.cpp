// The OSMesa face (Mesa's <GL/osmesa.h> contract): contexts, MakeCurrent,
// buffer layout (formats, Y_UP, ROW_LENGTH), queries, threads, and rendering
// bad input without writing outside what it may write.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <latch>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

// The caller's colour buffer with guard bytes on both sides.
class GuardedBuffer {
 public:
  static constexpr size_t kGuard = 1024;
  static constexpr uint8_t kCanary = 0x5A;

  GuardedBuffer(int width, int height, int bytes_per_pixel, int row_length = 0)
      : width_(width),
        height_(height),
        bpp_(bytes_per_pixel),
        row_(row_length > 0 ? row_length : width),
        bytes_(kGuard * 2 + static_cast<size_t>(row_) * height * bytes_per_pixel, kCanary) {}

  void* data() { return bytes_.data() + kGuard; }
  size_t size() const { return bytes_.size() - 2 * kGuard; }
  uint8_t* row(int r) { return bytes_.data() + kGuard + static_cast<size_t>(r) * row_ * bpp_; }
  // Byte c of the pixel in memory row r, column x (rows as they lie in memory).
  uint8_t at(int r, int x, int c) { return row(r)[x * bpp_ + c]; }
  std::vector<uint8_t> pixel(int r, int x) {
    return std::vector<uint8_t>(row(r) + x * bpp_, row(r) + (x + 1) * bpp_);
  }
  bool GuardsIntact() const {
    for (size_t i = 0; i < kGuard; ++i)
      if (bytes_[i] != kCanary || bytes_[bytes_.size() - 1 - i] != kCanary) return false;
    return true;
  }
  void Fill(uint8_t v) { std::memset(data(), v, size()); }
  std::vector<uint8_t> Contents() const {
    return std::vector<uint8_t>(bytes_.begin() + kGuard, bytes_.end() - kGuard);
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_, bpp_, row_;
  std::vector<uint8_t> bytes_;
};

using Rgba = std::vector<uint8_t>;

// Releases whatever the test left current and destroys its contexts.
// Buffers belong to the fixture so they outlive the contexts rendering into
// them (a renderer may write at the flush that releasing a context causes).
class OSMesa : public ::testing::Test {
 protected:
  GuardedBuffer& NewBuffer(int width, int height, int bpp, int row_length = 0) {
    return buffers_.emplace_back(width, height, bpp, row_length);
  }
  OSMesaContext Create(GLenum format, int depth = 24) {
    OSMesaContext c = OSMesaCreateContextExt(format, depth, 0, 0, nullptr);
    if (c) contexts_.push_back(c);
    return c;
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    for (OSMesaContext c : contexts_) OSMesaDestroyContext(c);
  }
  std::vector<OSMesaContext> contexts_;
  std::deque<GuardedBuffer> buffers_;
};

GLint OSMesaInt(GLint pname) {
  GLint v = -12345;
  OSMesaGetIntegerv(pname, &v);
  return v;
}

// Each format and the bytes of (r, g, b, a) = (51, 102, 153, 204) in it.
struct FormatCase {
  GLenum format;
  const char* name;
  int bpp;
  Rgba bytes;  // the clear colour's bytes in memory order
};

const FormatCase kFormats[] = {
    {OSMESA_RGBA, "RGBA", 4, {51, 102, 153, 204}}, {OSMESA_BGRA, "BGRA", 4, {153, 102, 51, 204}},
    {OSMESA_ARGB, "ARGB", 4, {204, 51, 102, 153}}, {OSMESA_RGB, "RGB", 3, {51, 102, 153}},
    {OSMESA_BGR, "BGR", 3, {153, 102, 51}},
};

TEST_F(OSMesa, CreateContextForEachFormat) {
  for (const FormatCase& f : kFormats) {
    SCOPED_TRACE(f.name);
    OSMesaContext a = OSMesaCreateContext(f.format, nullptr);
    EXPECT_NE(a, nullptr);
    OSMesaDestroyContext(a);
    EXPECT_NE(Create(f.format, 0), nullptr);
    EXPECT_NE(Create(f.format, 16), nullptr);
    EXPECT_NE(Create(f.format, 24), nullptr);
  }
}

TEST_F(OSMesa, CreateContextRejectsUnknownFormats) {
  EXPECT_EQ(OSMesaCreateContext(0x7ABC, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(GL_LUMINANCE, 16, 0, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(0xFFFFFFFFu, 16, 0, 0, nullptr), nullptr);
}

TEST_F(OSMesa, CreateContextAttribs) {
  const int plain[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(plain, nullptr);
  ASSERT_NE(c, nullptr);
  contexts_.push_back(c);
  GuardedBuffer& buf = NewBuffer(8, 8, 4);
  ASSERT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 8, 8), GL_TRUE);
  EXPECT_EQ(OSMesaInt(OSMESA_FORMAT), OSMESA_BGRA);
  EXPECT_GE(GetInt(GL_DEPTH_BITS), 24);

  const int compat_15[] = {OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           1,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
  OSMesaContext c15 = OSMesaCreateContextAttribs(compat_15, nullptr);
  EXPECT_NE(c15, nullptr);
  if (c15) contexts_.push_back(c15);
  const int empty[] = {0};
  OSMesaContext c0 = OSMesaCreateContextAttribs(empty, nullptr);
  EXPECT_NE(c0, nullptr);
  if (c0) contexts_.push_back(c0);
}

TEST_F(OSMesa, CreateContextAttribsRejectsWhatItCannotMake) {
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int gl32[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(gl32, nullptr), nullptr);
  const int gl30_compat[] = {OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                             0};
  EXPECT_EQ(OSMesaCreateContextAttribs(gl30_compat, nullptr), nullptr);
  const int bad_format[] = {OSMESA_FORMAT, 0x7ABC, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(bad_format, nullptr), nullptr);
}

// The depth buffer asked for is the one GL reports (§6.1.2 DEPTH_BITS):
// requests round to 16 or 24 bits, as Mesa's OSMesa gives them.
TEST_F(OSMesa, DepthBitsAsRequested) {
  GuardedBuffer& buf = NewBuffer(4, 4, 4);
  const std::pair<int, int> cases[] = {{0, 0}, {1, 16}, {16, 16}, {17, 24}, {24, 24}, {32, 24}};
  for (const auto& [requested, given] : cases) {
    SCOPED_TRACE(requested);
    OSMesaContext c = Create(OSMESA_RGBA, requested);
    ASSERT_NE(c, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
    EXPECT_EQ(GetInt(GL_DEPTH_BITS), given);
  }
}

// A MakeCurrent that fails returns GL_FALSE and changes nothing: the previous
// context stays current on its own buffer.
TEST_F(OSMesa, MakeCurrentFailuresChangeNothing) {
  OSMesaContext a = Create(OSMESA_RGBA);
  OSMesaContext b = Create(OSMESA_RGBA);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  GuardedBuffer& buf_a = NewBuffer(16, 16, 4);
  GuardedBuffer& other = NewBuffer(16, 16, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf_a.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  const GLint max_w = OSMesaInt(OSMESA_MAX_WIDTH);
  const GLint max_h = OSMesaInt(OSMESA_MAX_HEIGHT);
  ASSERT_GT(max_w, 0);
  ASSERT_GT(max_h, 0);

  struct Bad {
    const char* what;
    OSMesaContext ctx;
    void* buffer;
    GLenum type;
    GLsizei w, h;
  };
  const Bad bad[] = {
      {"other, null buffer", b, nullptr, GL_UNSIGNED_BYTE, 16, 16},
      {"other, GL_FLOAT", b, other.data(), GL_FLOAT, 16, 16},
      {"other, GL_BYTE", b, other.data(), GL_BYTE, 16, 16},
      {"other, width 0", b, other.data(), GL_UNSIGNED_BYTE, 0, 16},
      {"other, height 0", b, other.data(), GL_UNSIGNED_BYTE, 16, 0},
      {"other, width < 0", b, other.data(), GL_UNSIGNED_BYTE, -4, 16},
      {"other, width > MAX_WIDTH", b, other.data(), GL_UNSIGNED_BYTE, max_w + 1, 1},
      {"other, height > MAX_HEIGHT", b, other.data(), GL_UNSIGNED_BYTE, 1, max_h + 1},
      {"null context, a buffer", nullptr, other.data(), GL_UNSIGNED_BYTE, 16, 16},
      {"same, null buffer", a, nullptr, GL_UNSIGNED_BYTE, 16, 16},
      {"same, GL_FLOAT", a, other.data(), GL_FLOAT, 8, 8},
      {"same, width 0", a, other.data(), GL_UNSIGNED_BYTE, 0, 8},
      {"same, width > MAX_WIDTH", a, other.data(), GL_UNSIGNED_BYTE, max_w + 1, 1},
  };
  glDisable(GL_DITHER);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  for (const Bad& c : bad) {
    SCOPED_TRACE(c.what);
    EXPECT_EQ(OSMesaMakeCurrent(c.ctx, c.buffer, c.type, c.w, c.h), GL_FALSE);
    ASSERT_EQ(OSMesaGetCurrentContext(), a);
    EXPECT_EQ(OSMesaInt(OSMESA_WIDTH), 16);
    EXPECT_EQ(OSMesaInt(OSMESA_HEIGHT), 16);
    void* color = nullptr;
    GLint w = 0, h = 0, f = 0;
    EXPECT_EQ(OSMesaGetColorBuffer(a, &w, &h, &f, &color), GL_TRUE);
    EXPECT_EQ(color, buf_a.data());
    buf_a.Fill(0);
    glClear(GL_COLOR_BUFFER_BIT);  // still renders into a's buffer
    glFinish();
    EXPECT_EQ(buf_a.pixel(15, 15), (Rgba{51, 102, 153, 204}));
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  EXPECT_TRUE(buf_a.GuardsIntact());
  EXPECT_TRUE(other.GuardsIntact());
  for (uint8_t v : other.Contents()) ASSERT_EQ(v, GuardedBuffer::kCanary);
}

// Mesa's contract: MakeCurrent(NULL, NULL, ...) releases the current context.
TEST_F(OSMesa, MakeCurrentNullReleases) {
  OSMesaContext a = Create(OSMESA_RGBA);
  GuardedBuffer& buf = NewBuffer(8, 8, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 8, 8), GL_TRUE);
  EXPECT_EQ(OSMesaGetCurrentContext(), a);
  EXPECT_EQ(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0), GL_TRUE);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  buf.Fill(7);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);  // no context: ignored
  for (uint8_t v : buf.Contents()) ASSERT_EQ(v, 7);
  // And it can be made current again, with its state kept.
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 8, 8), GL_TRUE);
  EXPECT_EQ(GetFloats(GL_COLOR_CLEAR_VALUE, 4), (std::vector<float>{0, 0, 0, 0}));
}

// Several contexts at once: each keeps its own state and buffer.
TEST_F(OSMesa, SeveralContextsAndSwitching) {
  OSMesaContext a = Create(OSMESA_RGBA);
  OSMesaContext b = Create(OSMESA_BGRA, 16);
  OSMesaContext c = Create(OSMESA_RGB, 0);
  ASSERT_TRUE(a && b && c);
  GuardedBuffer& buf_a = NewBuffer(32, 32, 4);
  GuardedBuffer& buf_b = NewBuffer(16, 8, 4);
  GuardedBuffer& buf_c = NewBuffer(5, 7, 3);

  ASSERT_EQ(OSMesaMakeCurrent(a, buf_a.data(), GL_UNSIGNED_BYTE, 32, 32), GL_TRUE);
  glClearColor(1, 0, 0, 1);
  glMatrixMode(GL_PROJECTION);
  ASSERT_EQ(OSMesaMakeCurrent(b, buf_b.data(), GL_UNSIGNED_BYTE, 16, 8), GL_TRUE);
  EXPECT_EQ(OSMesaGetCurrentContext(), b);
  EXPECT_EQ(GetFloats(GL_COLOR_CLEAR_VALUE, 4), (std::vector<float>{0, 0, 0, 0}));
  EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(GetInts(GL_VIEWPORT, 4), (std::vector<GLint>{0, 0, 16, 8}));
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  ASSERT_EQ(OSMesaMakeCurrent(c, buf_c.data(), GL_UNSIGNED_BYTE, 5, 7), GL_TRUE);
  EXPECT_EQ(GetInt(GL_ALPHA_BITS), 0);
  EXPECT_EQ(GetInt(GL_DEPTH_BITS), 0);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();

  ASSERT_EQ(OSMesaMakeCurrent(a, buf_a.data(), GL_UNSIGNED_BYTE, 32, 32), GL_TRUE);
  EXPECT_EQ(GetFloats(GL_COLOR_CLEAR_VALUE, 4), (std::vector<float>{1, 0, 0, 1}));
  EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_PROJECTION);
  EXPECT_EQ(GetInts(GL_VIEWPORT, 4), (std::vector<GLint>{0, 0, 32, 32}));
  EXPECT_EQ(OSMesaInt(OSMESA_WIDTH), 32);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();

  EXPECT_EQ(buf_a.pixel(0, 0), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(buf_a.pixel(31, 31), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(buf_b.pixel(7, 15), (Rgba{255, 0, 0, 255}));  // BGRA: blue first
  EXPECT_EQ(buf_c.pixel(6, 4), (Rgba{0, 255, 0}));
  EXPECT_TRUE(buf_a.GuardsIntact());
  EXPECT_TRUE(buf_b.GuardsIntact());
  EXPECT_TRUE(buf_c.GuardsIntact());
}

// Destroying the current context leaves no context current (and no dangling
// pointer behind OSMesaGetCurrentContext); destroying another leaves it alone.
TEST_F(OSMesa, DestroyContexts) {
  OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_TRUE(a && b);
  GuardedBuffer buf(4, 4, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
  OSMesaDestroyContext(b);
  EXPECT_EQ(OSMesaGetCurrentContext(), a);
  OSMesaDestroyContext(a);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  glClear(GL_COLOR_BUFFER_BIT);  // ignored, no crash
  OSMesaDestroyContext(nullptr);
}

// MakeCurrent with a new buffer and size: rendering goes to the new buffer
// only, within its size; §2.11.1: the viewport is set only the first time.
TEST_F(OSMesa, NewBufferSizeOnMakeCurrent) {
  OSMesaContext a = Create(OSMESA_RGBA);
  GuardedBuffer& big = NewBuffer(32, 32, 4);
  GuardedBuffer& small = NewBuffer(16, 8, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, big.data(), GL_UNSIGNED_BYTE, 32, 32), GL_TRUE);
  ASSERT_EQ(OSMesaMakeCurrent(a, small.data(), GL_UNSIGNED_BYTE, 16, 8), GL_TRUE);
  EXPECT_EQ(OSMesaInt(OSMESA_WIDTH), 16);
  EXPECT_EQ(OSMesaInt(OSMESA_HEIGHT), 8);
  EXPECT_EQ(GetInts(GL_VIEWPORT, 4), (std::vector<GLint>{0, 0, 32, 32}));
  glDisable(GL_DITHER);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glFinish();
  for (int r = 0; r < 8; ++r)
    for (int x = 0; x < 16; ++x) ASSERT_EQ(small.pixel(r, x), (Rgba{51, 102, 153, 204}));
  // A primitive covering the 32x32 viewport stays inside the 16x8 buffer.
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 1, 1);
  glRectf(-1, -1, 1, 1);
  glFinish();
  EXPECT_EQ(small.pixel(7, 15), (Rgba{255, 255, 255, 255}));
  EXPECT_TRUE(small.GuardsIntact());
  for (uint8_t v : big.Contents()) ASSERT_EQ(v, GuardedBuffer::kCanary);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(OSMesa, GetIntegerv) {
  OSMesaContext a = Create(OSMESA_BGR);
  GuardedBuffer& buf = NewBuffer(24, 10, 3);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 24, 10), GL_TRUE);
  EXPECT_EQ(OSMesaInt(OSMESA_WIDTH), 24);
  EXPECT_EQ(OSMesaInt(OSMESA_HEIGHT), 10);
  EXPECT_EQ(OSMesaInt(OSMESA_FORMAT), OSMESA_BGR);
  EXPECT_EQ(OSMesaInt(OSMESA_TYPE), GL_UNSIGNED_BYTE);
  EXPECT_EQ(OSMesaInt(OSMESA_ROW_LENGTH), 0);
  EXPECT_EQ(OSMesaInt(OSMESA_Y_UP), 1);
  EXPECT_GE(OSMesaInt(OSMESA_MAX_WIDTH), 4096);
  EXPECT_GE(OSMesaInt(OSMESA_MAX_HEIGHT), 4096);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 20);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  EXPECT_EQ(OSMesaInt(OSMESA_ROW_LENGTH), 20);
  EXPECT_EQ(OSMesaInt(OSMESA_Y_UP), 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// utahgl's rule (Mesa 22 ignores both silently and even keeps a row length of
// -1): an unknown name is GL_INVALID_ENUM on the current context, a negative
// row length GL_INVALID_VALUE, and neither changes anything.
TEST_F(OSMesa, GetIntegervAndPixelStoreErrors) {
  OSMesaContext a = Create(OSMESA_RGBA);
  GuardedBuffer& buf = NewBuffer(8, 8, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 8, 8), GL_TRUE);
  GLint v = 42;
  OSMesaGetIntegerv(0x7ABC, &v);
  EXPECT_EQ(v, 42);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  OSMesaPixelStore(0x7ABC, 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(OSMesaInt(OSMESA_ROW_LENGTH), 0);
  EXPECT_EQ(OSMesaInt(OSMESA_Y_UP), 1);
}

// Renders a red rect over the lower-left quadrant of a black 32x32 frame.
void DrawLowerLeftQuadrant() {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 0, 0, 1);
  glRectf(-1, -1, 0, 0);  // window x, y in [0, 16): 16 x 16 pixel centres
  glFinish();
}

// OSMESA_Y_UP 1 (the default): row 0 of the buffer is the bottom of the image.
TEST_F(OSMesa, YUpPutsRowZeroAtTheBottom) {
  OSMesaContext a = Create(OSMESA_RGBA);
  GuardedBuffer& buf = NewBuffer(32, 32, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 32, 32), GL_TRUE);
  DrawLowerLeftQuadrant();
  for (int r = 0; r < 32; ++r) {
    for (int x = 0; x < 32; ++x) {
      const bool red = r < 16 && x < 16;
      ASSERT_EQ(buf.pixel(r, x), (red ? Rgba{255, 0, 0, 255} : Rgba{0, 0, 0, 0}))
          << "memory row " << r << ", x " << x;
    }
  }
  EXPECT_TRUE(buf.GuardsIntact());
}

// OSMESA_Y_UP 0: row 0 of the buffer is the top of the image.
TEST_F(OSMesa, YDownPutsRowZeroAtTheTop) {
  OSMesaContext a = Create(OSMESA_RGBA);
  GuardedBuffer& buf = NewBuffer(32, 32, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 32, 32), GL_TRUE);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  DrawLowerLeftQuadrant();
  for (int r = 0; r < 32; ++r) {
    for (int x = 0; x < 32; ++x) {
      const bool red = r >= 16 && x < 16;
      ASSERT_EQ(buf.pixel(r, x), (red ? Rgba{255, 0, 0, 255} : Rgba{0, 0, 0, 0}))
          << "memory row " << r << ", x " << x;
    }
  }
  EXPECT_TRUE(buf.GuardsIntact());
  // glReadPixels still returns the bottom row first (§4.3.2).
  uint8_t px[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 255);
  glReadPixels(0, 31, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 0);
}

// OSMESA_ROW_LENGTH larger than the width: rows are row_length pixels apart
// and only the first `width` pixels of each are written.
TEST_F(OSMesa, RowLengthLeavesTheRestOfEachRow) {
  for (int y_up : {1, 0}) {
    SCOPED_TRACE(y_up ? "Y_UP 1" : "Y_UP 0");
    OSMesaContext a = Create(OSMESA_RGBA);
    GuardedBuffer& buf = NewBuffer(32, 32, 4, 40);
    ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 32, 32), GL_TRUE);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 40);
    OSMesaPixelStore(OSMESA_Y_UP, y_up);
    DrawLowerLeftQuadrant();
    for (int r = 0; r < 32; ++r) {
      const int y = y_up ? r : 31 - r;
      for (int x = 0; x < 40; ++x) {
        const Rgba want = x >= 32              ? Rgba(4, GuardedBuffer::kCanary)
                          : (y < 16 && x < 16) ? Rgba{255, 0, 0, 255}
                                               : Rgba{0, 0, 0, 0};
        ASSERT_EQ(buf.pixel(r, x), want) << "memory row " << r << ", x " << x;
      }
    }
    EXPECT_TRUE(buf.GuardsIntact());
  }
}

TEST_F(OSMesa, GetColorBuffer) {
  OSMesaContext a = Create(OSMESA_ARGB);
  GLint w = -1, h = -1, f = -1;
  void* p = &w;
  EXPECT_EQ(OSMesaGetColorBuffer(a, &w, &h, &f, &p), GL_FALSE);  // no buffer yet
  GuardedBuffer& buf = NewBuffer(12, 9, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 12, 9), GL_TRUE);
  EXPECT_EQ(OSMesaGetColorBuffer(a, &w, &h, &f, &p), GL_TRUE);
  EXPECT_EQ(w, 12);
  EXPECT_EQ(h, 9);
  EXPECT_EQ(f, OSMESA_ARGB);
  EXPECT_EQ(p, buf.data());
}

// The depth buffer: present when asked for, cleared by glClear.
TEST_F(OSMesa, GetDepthBuffer) {
  OSMesaContext a = Create(OSMESA_RGBA, 24);
  GuardedBuffer& buf = NewBuffer(8, 6, 4);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 8, 6), GL_TRUE);
  GLint w = 0, h = 0, bpv = 0;
  void* p = nullptr;
  ASSERT_EQ(OSMesaGetDepthBuffer(a, &w, &h, &bpv, &p), GL_TRUE);
  EXPECT_EQ(w, 8);
  EXPECT_EQ(h, 6);
  ASSERT_TRUE(bpv == 2 || bpv == 4) << bpv;
  ASSERT_NE(p, nullptr);
  auto value = [&](int i) -> uint32_t {
    return bpv == 2 ? static_cast<const uint16_t*>(p)[i] : static_cast<const uint32_t*>(p)[i];
  };
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glFinish();
  const uint32_t far = value(0);
  EXPECT_NE(far, 0u);
  for (int i = 0; i < w * h; ++i) ASSERT_EQ(value(i), far) << i;
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glFinish();
  for (int i = 0; i < w * h; ++i) ASSERT_EQ(value(i), 0u) << i;
  // A context without depth has none to give.
  OSMesaContext nodepth = Create(OSMESA_RGBA, 0);
  ASSERT_EQ(OSMesaMakeCurrent(nodepth, buf.data(), GL_UNSIGNED_BYTE, 8, 6), GL_TRUE);
  EXPECT_EQ(OSMesaGetDepthBuffer(nodepth, &w, &h, &bpv, &p), GL_FALSE);
  EXPECT_EQ(p, nullptr);
}

TEST_F(OSMesa, GetProcAddress) {
  EXPECT_EQ(OSMesaGetProcAddress("glEnable"), reinterpret_cast<OSMESAproc>(&glEnable));
  EXPECT_EQ(OSMesaGetProcAddress("glBegin"), reinterpret_cast<OSMESAproc>(&glBegin));
  EXPECT_EQ(OSMesaGetProcAddress("glVertex3f"), reinterpret_cast<OSMESAproc>(&glVertex3f));
  EXPECT_EQ(OSMesaGetProcAddress("glGetLightfv"), reinterpret_cast<OSMESAproc>(&glGetLightfv));
  EXPECT_EQ(OSMesaGetProcAddress("glLoadTransposeMatrixf"),
            reinterpret_cast<OSMESAproc>(&glLoadTransposeMatrixf));
  EXPECT_EQ(OSMesaGetProcAddress("glTexImage2D"), reinterpret_cast<OSMESAproc>(&glTexImage2D));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaMakeCurrent"),
            reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaGetProcAddress"),
            reinterpret_cast<OSMESAproc>(&OSMesaGetProcAddress));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaCreateContextExt"),
            reinterpret_cast<OSMESAproc>(&OSMesaCreateContextExt));
  EXPECT_EQ(OSMesaGetProcAddress("glNoSuchFunction"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaNoSuchFunction"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(""), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("glenable"), nullptr);  // names are case-sensitive
}

// Each format's byte order, for glClear and for a drawn primitive, on an odd
// width so 3-byte rows are not accidentally aligned.
TEST_F(OSMesa, FormatByteOrder) {
  constexpr int kW = 7, kH = 5;
  for (const FormatCase& f : kFormats) {
    SCOPED_TRACE(f.name);
    OSMesaContext a = Create(f.format, 0);
    ASSERT_NE(a, nullptr);
    GuardedBuffer& buf = NewBuffer(kW, kH, f.bpp);
    ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glDisable(GL_DITHER);  // §4.1.9: exact colours then land exactly
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    for (int r = 0; r < kH; ++r)
      for (int x = 0; x < kW; ++x) ASSERT_EQ(buf.pixel(r, x), f.bytes) << r << "," << x;
    // The same colour drawn over a cleared frame: glRect over the left 3 columns.
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glRectf(-1.0f, -1.0f, -1.0f + 2.0f * 3.0f / kW, 1.0f);
    glFinish();
    for (int r = 0; r < kH; ++r)
      for (int x = 0; x < kW; ++x)
        ASSERT_EQ(buf.pixel(r, x), x < 3 ? f.bytes : Rgba(f.bpp, 0)) << r << "," << x;
    EXPECT_TRUE(buf.GuardsIntact());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

// Contexts used from two threads at once, each its own context and buffer:
// current contexts are per thread and nothing leaks between them.
TEST_F(OSMesa, TwoThreadsAtOnce) {
  constexpr int kFrames = 200;
  std::latch start(2);
  std::atomic<int> failures{0};
  std::string first_failure[2];

  auto worker = [&](int id) {
    const int w = id == 0 ? 40 : 24, h = id == 0 ? 24 : 40;
    const float shade = id == 0 ? 0.2f : 0.8f;  // 51 or 204
    const uint8_t clear_byte = id == 0 ? 51 : 204;
    auto fail = [&](const std::string& what) {  // each thread writes only its own slot
      if (first_failure[id].empty()) first_failure[id] = what;
      failures.fetch_add(1);
    };
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (!c) return fail("create");
    GuardedBuffer buf(w, h, 4);
    start.arrive_and_wait();
    if (!OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, w, h)) return fail("make current");
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_DITHER);
    for (int frame = 0; frame < kFrames && failures.load() == 0; ++frame) {
      if (OSMesaGetCurrentContext() != c) fail("current context changed");
      glClearColor(shade, shade, shade, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glColor3f(1.0f, 0.0f, static_cast<float>(id));
      glRectf(-1, -1, 0, 0);  // lower-left quadrant
      glFinish();
      GLint vp[4] = {};
      glGetIntegerv(GL_VIEWPORT, vp);
      if (vp[2] != w || vp[3] != h) fail("viewport");
      const Rgba rect = {255, 0, static_cast<uint8_t>(id ? 255 : 0), 255};
      const Rgba bg = {clear_byte, clear_byte, clear_byte, 255};
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (buf.pixel(y, x) != ((x < w / 2 && y < h / 2) ? rect : bg))
            return fail("pixel " + std::to_string(x) + "," + std::to_string(y) + " frame " +
                        std::to_string(frame));
      if (glGetError() != GL_NO_ERROR) fail("GL error");
    }
    if (!buf.GuardsIntact()) fail("guard bytes");
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(c);
  };
  OSMesaContext mine = Create(OSMESA_RGBA);
  GuardedBuffer& main_buf = NewBuffer(4, 4, 4);
  ASSERT_EQ(OSMesaMakeCurrent(mine, main_buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
  std::thread t0(worker, 0), t1(worker, 1);
  t0.join();
  t1.join();
  EXPECT_EQ(failures.load(), 0) << first_failure[0] << " / " << first_failure[1];
  EXPECT_EQ(OSMesaGetCurrentContext(), mine);  // the threads did not touch this one's binding
  EXPECT_EQ(OSMesaInt(OSMESA_WIDTH), 4);
}

// Bad input survives: no crash, no write outside the buffer (guard bytes), and
// nothing outside the viewport (clipping, §2.12) is touched.
class OSMesaBadInput : public OSMesa {
 protected:
  static constexpr int kSize = 32;
  static constexpr int kVp = 8;  // viewport (8, 8, 16, 16)

  void SetUp() override {
    ctx_ = Create(OSMESA_RGBA, 24);
    ASSERT_NE(ctx_, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, kSize, kSize), GL_TRUE);
    glDisable(GL_DITHER);
  }

  void Clear() {
    glViewport(0, 0, kSize, kSize);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    glViewport(kVp, kVp, kSize - 2 * kVp, kSize - 2 * kVp);
  }

  // True when every pixel more than `margin` pixels outside the viewport still
  // has the clear colour. Polygons are clipped to the viewport exactly (margin
  // 0); a point or line on the edge of the view volume may rasterize pixels
  // just beyond it (§3.3, §3.4: nothing scissors to the viewport), so 1.
  ::testing::AssertionResult OutsideViewportUntouched(int margin = 0) {
    glFinish();
    if (!buf_.GuardsIntact()) return ::testing::AssertionFailure() << "guard bytes overwritten";
    const int lo = kVp - margin, hi = kSize - kVp + margin;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const bool inside = x >= lo && x < hi && y >= lo && y < hi;
        if (!inside && buf_.pixel(y, x) != Rgba{51, 102, 153, 204})
          return ::testing::AssertionFailure() << "pixel " << x << "," << y << " written";
      }
    return ::testing::AssertionSuccess();
  }

  bool Unchanged() {
    glFinish();
    return buf_.Contents() == cleared_;
  }

  OSMesaContext ctx_ = nullptr;
  GuardedBuffer buf_{kSize, kSize, 4};
  std::vector<uint8_t> cleared_;
};

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void Draw(GLenum mode, const std::vector<std::array<float, 4>>& v) {
  glBegin(mode);
  for (const auto& p : v) glVertex4f(p[0], p[1], p[2], p[3]);
  glEnd();
}

TEST_F(OSMesaBadInput, NonFiniteAndHugeCoordinates) {
  const std::vector<std::pair<const char*, std::vector<std::array<float, 4>>>> cases = {
      {"NaN x", {{kNaN, 0, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}}},
      {"NaN everywhere", {{kNaN, kNaN, kNaN, kNaN}, {kNaN, 1, 0, 1}, {0, kNaN, 0, 1}}},
      {"NaN z", {{-1, -1, kNaN, 1}, {1, -1, 0, 1}, {0, 1, 0, 1}}},
      {"NaN w", {{-1, -1, 0, kNaN}, {1, -1, 0, 1}, {0, 1, 0, 1}}},
      {"+Inf x", {{kInf, 0, 0, 1}, {-1, -1, 0, 1}, {-1, 1, 0, 1}}},
      {"-Inf y, +Inf w", {{0, -kInf, 0, 1}, {1, 1, 0, kInf}, {-1, 1, 0, 1}}},
      {"Inf everywhere", {{kInf, kInf, kInf, kInf}, {-kInf, kInf, 0, 1}, {0, -kInf, -kInf, 1}}},
      {"1e30", {{-1e30f, -1e30f, 0, 1}, {1e30f, -1e30f, 0, 1}, {0, 1e30f, 0, 1}}},
      {"1e30 z", {{-1, -1, 1e30f, 1}, {1, -1, -1e30f, 1}, {0, 1, 0, 1}}},
      {"3e38 mixed", {{3e38f, -3e38f, 3e38f, 1}, {-3e38f, 3e38f, 0, 1}, {0, 0, 0, 1}}},
      {"tiny w", {{-1, -1, 0, 1e-30f}, {1, -1, 0, 1e-30f}, {0, 1, 0, 1e-30f}}},
      {"w = 0", {{1, 0, 0, 0}, {0, 1, 0, 0}, {-1, -1, 0, 1}}},
      {"negative w", {{-1, -1, 0, -1}, {1, -1, 0, -1}, {0, 1, 0, -1}}},
      {"mixed sign w", {{-1, -1, 0, -1}, {1, -1, 0, 1}, {0, 1, 0, 1}}},
      {"denormals", {{1e-40f, 0, 0, 1}, {0, 1e-40f, 0, 1}, {-1e-40f, -1e-40f, 0, 1}}},
  };
  const GLenum modes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_POLYGON,
                          GL_POINTS,    GL_LINES,          GL_LINE_STRIP,   GL_LINE_LOOP};
  for (bool depth : {false, true}) {
    for (const auto& [name, verts] : cases) {
      for (GLenum mode : modes) {
        SCOPED_TRACE(std::string(name) + ", mode " + std::to_string(mode) +
                     (depth ? ", depth test" : ""));
        Clear();
        if (depth)
          glEnable(GL_DEPTH_TEST);
        else
          glDisable(GL_DEPTH_TEST);
        glColor3f(1, 1, 1);
        Draw(mode, verts);
        const bool polygon = mode >= GL_TRIANGLES;
        ASSERT_TRUE(OutsideViewportUntouched(polygon ? 0 : 1));
      }
    }
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// The same through lighting and non-finite normals, colours and matrices.
TEST_F(OSMesaBadInput, NonFiniteStateAndMatrices) {
  const std::vector<std::pair<const char*, std::function<void()>>> setups = {
      {"NaN normal, lighting",
       [] {
         glEnable(GL_LIGHTING);
         glEnable(GL_LIGHT0);
         glNormal3f(kNaN, kNaN, kNaN);
       }},
      {"zero normal, normalize",
       [] {
         glEnable(GL_LIGHTING);
         glEnable(GL_LIGHT0);
         glEnable(GL_NORMALIZE);
         glNormal3f(0, 0, 0);
       }},
      {"Inf colour", [] { glColor4f(kInf, -kInf, kNaN, kInf); }},
      {"NaN modelview", [] { glScalef(kNaN, 1, 1); }},
      {"Inf modelview", [] { glTranslatef(kInf, 0, 0); }},
      {"huge projection",
       [] {
         glMatrixMode(GL_PROJECTION);
         glScalef(1e30f, 1e30f, 1e30f);
         glMatrixMode(GL_MODELVIEW);
       }},
      {"singular modelview",
       [] {
         glEnable(GL_LIGHTING);
         glEnable(GL_LIGHT0);
         glScalef(0, 0, 0);
       }},
      {"NaN ortho",
       [] {
         glMatrixMode(GL_PROJECTION);
         glOrtho(kNaN, 1, -1, 1, -1, 1);
         glMatrixMode(GL_MODELVIEW);
       }},
      {"NaN depth range", [] { glDepthRange(kNaN, kNaN); }},
      {"NaN light position",
       [] {
         glEnable(GL_LIGHTING);
         glEnable(GL_LIGHT0);
         const float p[4] = {kNaN, 0, 1, 1};
         glLightfv(GL_LIGHT0, GL_POSITION, p);
         glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 10.0f);
       }},
  };
  for (const auto& [name, setup] : setups) {
    SCOPED_TRACE(name);
    Clear();
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    setup();
    Draw(GL_TRIANGLES, {{-1, -1, 0, 1}, {1, -1, 0, 1}, {0, 1, 0, 1}});
    Draw(GL_QUADS, {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}});
    glRectf(-2, -2, 2, 2);
    ASSERT_TRUE(OutsideViewportUntouched());
    // Back to sane state for the next case.
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);
    glDepthRange(0, 1);
    glNormal3f(0, 0, 1);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
}

// §2.6.1 / §3.5: zero-area triangles cover no pixel; incomplete primitives
// (too few vertices) are ignored.
TEST_F(OSMesaBadInput, DegenerateAndIncompletePrimitivesDrawNothing) {
  const std::vector<std::pair<const char*, std::function<void()>>> draws = {
      {"all vertices equal",
       [] {
         Draw(GL_TRIANGLES, {{0.1f, 0.1f, 0, 1}, {0.1f, 0.1f, 0, 1}, {0.1f, 0.1f, 0, 1}});
       }},
      {"collinear",
       [] {
         Draw(GL_TRIANGLES, {{-1, -1, 0, 1}, {0.3f, 0.3f, 0, 1}, {1, 1, 0, 1}});
       }},
      {"collinear horizontal",
       [] {
         Draw(GL_TRIANGLES, {{-1, 0.3f, 0, 1}, {1, 0.3f, 0, 1}, {0, 0.3f, 0, 1}});
       }},
      {"zero-width rect", [] { glRectf(0.25f, -1, 0.25f, 1); }},
      {"zero-height rect", [] { glRectf(-1, 0.5f, 1, 0.5f); }},
      {"triangles, 2 vertices",
       [] {
         Draw(GL_TRIANGLES, {{-1, -1, 0, 1}, {1, -1, 0, 1}});
       }},
      {"strip, 2 vertices",
       [] {
         Draw(GL_TRIANGLE_STRIP, {{-1, -1, 0, 1}, {1, -1, 0, 1}});
       }},
      {"fan, 2 vertices",
       [] {
         Draw(GL_TRIANGLE_FAN, {{-1, -1, 0, 1}, {1, -1, 0, 1}});
       }},
      {"quads, 3 vertices",
       [] {
         Draw(GL_QUADS, {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}});
       }},
      {"quad strip, 3 vertices",
       [] {
         Draw(GL_QUAD_STRIP, {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}});
       }},
      {"polygon, 2 vertices",
       [] {
         Draw(GL_POLYGON, {{-1, -1, 0, 1}, {1, 1, 0, 1}});
       }},
      {"lines, 1 vertex",
       [] {
         Draw(GL_LINES, {{-1, -1, 0, 1}});
       }},
      {"line strip, 1 vertex",
       [] {
         Draw(GL_LINE_STRIP, {{-1, -1, 0, 1}});
       }},
      {"no vertices", [] { Draw(GL_TRIANGLES, {}); }},
      {"all behind the near plane",
       [] {
         Draw(GL_TRIANGLES, {{-1, -1, -2, 1}, {1, -1, -2, 1}, {0, 1, -2, 1}});
       }},
      {"all outside the right plane",
       [] {
         Draw(GL_TRIANGLES, {{1.5f, -1, 0, 1}, {3, -1, 0, 1}, {2, 1, 0, 1}});
       }},
  };
  for (const auto& [name, draw] : draws) {
    SCOPED_TRACE(name);
    Clear();
    cleared_ = buf_.Contents();
    glColor3f(1, 1, 1);
    draw();
    EXPECT_TRUE(Unchanged());
    EXPECT_TRUE(buf_.GuardsIntact());
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A rect far larger than the view volume is clipped to exactly the viewport;
// one at 1e30 must at least stay inside it.
TEST_F(OSMesaBadInput, HugeRects) {
  Clear();
  glColor3f(1, 1, 1);
  glRectf(-1e4f, -1e4f, 1e4f, 1e4f);
  EXPECT_TRUE(OutsideViewportUntouched());
  for (int y = kVp; y < kSize - kVp; ++y)
    for (int x = kVp; x < kSize - kVp; ++x)
      ASSERT_EQ(buf_.pixel(y, x), (Rgba{255, 255, 255, 255})) << x << "," << y;
  for (float big : {1e30f, 3e38f, kInf}) {
    SCOPED_TRACE(big);
    Clear();
    glRectf(-big, -big, big, big);
    glRectd(-1e300, -1e300, 1e300, 1e300);
    glRecti(std::numeric_limits<GLint>::min(), std::numeric_limits<GLint>::min(),
            std::numeric_limits<GLint>::max(), std::numeric_limits<GLint>::max());
    EXPECT_TRUE(OutsideViewportUntouched());
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Viewports larger than the buffer, or off it: nothing written past its edges.
TEST_F(OSMesaBadInput, ViewportLargerThanOrOffTheBuffer) {
  Clear();
  glViewport(-1000, -1000, 3000, 3000);
  glColor3f(1, 1, 1);
  glRectf(-1, -1, 1, 1);
  glFinish();
  EXPECT_TRUE(buf_.GuardsIntact());
  EXPECT_EQ(buf_.pixel(0, 0), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(buf_.pixel(31, 31), (Rgba{255, 255, 255, 255}));

  const GLint max = GetInts(GL_MAX_VIEWPORT_DIMS, 2)[0];
  for (const std::array<GLint, 4>& vp : std::vector<std::array<GLint, 4>>{
           {0, 0, max, max},
           {-max, -max, max, max},
           {-max / 2, 5, max, 20},
           {100, 100, 32, 32},
           {-100, -100, 32, 32},
           {std::numeric_limits<GLint>::max() - 10, 0, 32, 32},
           {std::numeric_limits<GLint>::min(), std::numeric_limits<GLint>::min(), max, max}}) {
    SCOPED_TRACE(std::to_string(vp[0]) + "," + std::to_string(vp[1]));
    Clear();
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    glEnable(GL_DEPTH_TEST);
    glRectf(-1, -1, 1, 1);
    Draw(GL_TRIANGLES, {{-1, -1, 0.5f, 1}, {1, -1, 0, 1}, {0, 1, -0.5f, 1}});
    Draw(GL_LINES, {{-1, -1, 0, 1}, {1, 1, 0, 1}});
    Draw(GL_POINTS, {{0, 0, 0, 1}, {-1, -1, 0, 1}, {1, 1, 0, 1}});
    glFinish();
    EXPECT_TRUE(buf_.GuardsIntact());
  }
  // Off the buffer entirely: nothing at all is written.
  Clear();
  cleared_ = buf_.Contents();
  glViewport(100, 100, 32, 32);
  glRectf(-1, -1, 1, 1);
  EXPECT_TRUE(Unchanged());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace utahgl_test
