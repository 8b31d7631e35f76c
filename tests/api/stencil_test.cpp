// The stencil test (§4.1.5), its writemask and clear (§4.2.2, §4.2.3), its
// state (tables 6.16-6.17) and glReadPixels of STENCIL_INDEX (§4.3.2), through
// the public API on an OSMesa context with an 8-bit stencil buffer.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cstdint>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

constexpr int kW = 16, kH = 8;

// A fresh context with 24-bit depth and `stencil_bits` stencil bits requested.
class Stencil : public GLTest {
 protected:
  Stencil() : Stencil(8) {}
  explicit Stencil(GLint stencil_bits)
      : GLTest({.width = kW, .height = kH, .stencil_bits = stencil_bits}) {}
  void SetUp() override {
    GLTest::SetUp();
    glClear(GL_COLOR_BUFFER_BIT);  // zeros, not the canary
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kW, 0, kH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    ASSERT_GL_ERROR(GL_NO_ERROR);
  }

  bool Drawn(int x, int y) const { return Pixel(x, y)[0] == 255; }

  std::vector<uint8_t> ReadStencil() {
    std::vector<uint8_t> s(kW * kH, 0xEE);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kW, kH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.data());
    return s;
  }

  // Column x of the stencil buffer takes values[x % n] (stencil ALWAYS, REPLACE).
  void FillColumns(const std::vector<uint8_t>& values) {
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    for (int x = 0; x < kW; ++x) {
      glStencilFunc(GL_ALWAYS, values[x % values.size()], 0xff);
      glRecti(x, 0, x + 1, kH);
    }
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  // A red rectangle over the whole buffer at depth z (window z = (1 - z) / 2 here).
  void DrawAll(float z = 0.0f) {
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, z);
    glVertex3f(kW, 0, z);
    glVertex3f(kW, kH, z);
    glVertex3f(0, kH, z);
    glEnd();
  }
};

TEST_F(Stencil, Defaults) {
  EXPECT_EQ(glIsEnabled(GL_STENCIL_TEST), GL_FALSE);
  EXPECT_EQ(GetInt(GL_STENCIL_FUNC), GL_ALWAYS);
  EXPECT_EQ(GetInt(GL_STENCIL_VALUE_MASK), 0xff);
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 0);
  EXPECT_EQ(GetInt(GL_STENCIL_FAIL), GL_KEEP);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_FAIL), GL_KEEP);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_PASS), GL_KEEP);
  EXPECT_EQ(GetInt(GL_STENCIL_WRITEMASK), 0xff);
  EXPECT_EQ(GetInt(GL_STENCIL_CLEAR_VALUE), 0);
  EXPECT_EQ(GetInt(GL_STENCIL_BITS), 8);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(Stencil, StateRoundTripsAndRefIsClampedWhenQueried) {
  glEnable(GL_STENCIL_TEST);
  EXPECT_EQ(glIsEnabled(GL_STENCIL_TEST), GL_TRUE);
  glStencilFunc(GL_GEQUAL, 42, 0x1234);
  glStencilOp(GL_INCR_WRAP, GL_INVERT, GL_DECR_WRAP);
  glStencilMask(0xabcd);
  glClearStencil(300);
  EXPECT_EQ(GetInt(GL_STENCIL_FUNC), GL_GEQUAL);
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 42);
  EXPECT_EQ(GetInt(GL_STENCIL_VALUE_MASK), 0x1234);
  EXPECT_EQ(GetInt(GL_STENCIL_FAIL), GL_INCR_WRAP);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_FAIL), GL_INVERT);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_PASS), GL_DECR_WRAP);
  EXPECT_EQ(GetInt(GL_STENCIL_WRITEMASK), 0xabcd);
  EXPECT_EQ(GetInt(GL_STENCIL_CLEAR_VALUE), 300);
  glStencilFunc(GL_LESS, 300, ~0u);
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 255);             // [0, 2^s - 1]
  EXPECT_EQ(GetInt(GL_STENCIL_VALUE_MASK), INT_MAX);  // §6.1.2: saturated
  glStencilFunc(GL_LESS, -5, 0);
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(Stencil, ErrorsLeaveStateAlone) {
  glStencilFunc(GL_LESS, 3, 0x0f);
  glStencilOp(GL_ZERO, GL_REPLACE, GL_INCR);
  glStencilFunc(GL_NEVER - 1, 5, 0xff);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glStencilFunc(GL_KEEP, 5, 0xff);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  for (int bad = 0; bad < 3; ++bad) {
    GLenum ops[3] = {GL_KEEP, GL_KEEP, GL_KEEP};
    ops[bad] = GL_LESS;
    glStencilOp(ops[0], ops[1], ops[2]);
    EXPECT_GL_ERROR(GL_INVALID_ENUM) << "argument " << bad;
  }
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP + 2);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBegin(GL_POINTS);
  glStencilFunc(GL_ALWAYS, 1, 1);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glStencilMask(1);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_POINTS);
  glClearStencil(1);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_STENCIL_FUNC), GL_LESS);
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 3);
  EXPECT_EQ(GetInt(GL_STENCIL_VALUE_MASK), 0x0f);
  EXPECT_EQ(GetInt(GL_STENCIL_FAIL), GL_ZERO);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_FAIL), GL_REPLACE);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_PASS), GL_INCR);
  EXPECT_EQ(GetInt(GL_STENCIL_WRITEMASK), 0xff);
  EXPECT_EQ(GetInt(GL_STENCIL_CLEAR_VALUE), 0);
}

TEST_F(Stencil, ClearMasksTheValueAndHonoursTheWritemask) {
  glClearStencil(0x1ab);  // masked to 8 bits: 0xab
  glClear(GL_STENCIL_BUFFER_BIT);
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 0xab);
  glStencilMask(0x0f);
  glClearStencil(0x50);
  glClear(GL_STENCIL_BUFFER_BIT);
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 0xa0);
  glStencilMask(0);
  glClearStencil(0xff);
  glClear(GL_STENCIL_BUFFER_BIT);
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 0xa0);
  // A colour-only clear leaves the stencil buffer.
  glStencilMask(0xff);
  glClear(GL_COLOR_BUFFER_BIT);
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 0xa0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

bool Expected(GLenum func, uint32_t ref, uint32_t stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return ref < stored;
    case GL_EQUAL: return ref == stored;
    case GL_LEQUAL: return ref <= stored;
    case GL_GREATER: return ref > stored;
    case GL_NOTEQUAL: return ref != stored;
    case GL_GEQUAL: return ref >= stored;
    default: return true;
  }
}

TEST_F(Stencil, EveryFunctionComparesTheReferenceWithTheStoredValue) {
  const std::vector<uint8_t> values = {0, 99, 100, 101, 255, 7, 100, 200};
  for (GLenum func = GL_NEVER; func <= GL_ALWAYS; ++func) {
    FillColumns(values);
    glStencilFunc(func, 100, 0xff);
    DrawAll();
    for (int x = 0; x < kW; ++x) {
      EXPECT_EQ(Drawn(x, 3), Expected(func, 100, values[x % values.size()]))
          << "func 0x" << std::hex << func << " column " << std::dec << x;
    }
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(Stencil, ValueMaskAppliesToBothSides) {
  FillColumns({0x35});
  glStencilFunc(GL_EQUAL, 0x05, 0x0f);  // 0x05 == 0x05
  DrawAll();
  EXPECT_TRUE(Drawn(0, 0));
  glClear(GL_COLOR_BUFFER_BIT);
  glStencilFunc(GL_EQUAL, 0x15, 0xf0);  // 0x10 != 0x30
  DrawAll();
  EXPECT_FALSE(Drawn(0, 0));
  glStencilFunc(GL_LESS, 0x1ff, 0x0f);  // ref clamped to 0xff: 0x0f < 0x05 fails
  DrawAll();
  EXPECT_FALSE(Drawn(0, 0));
}

uint8_t Apply(GLenum op, uint8_t s, uint8_t ref) {
  switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return ref;
    case GL_INCR: return s == 255 ? 255 : s + 1;
    case GL_DECR: return s == 0 ? 0 : s - 1;
    case GL_INVERT: return static_cast<uint8_t>(~s);
    case GL_INCR_WRAP: return static_cast<uint8_t>(s + 1);
    case GL_DECR_WRAP: return static_cast<uint8_t>(s - 1);
    default: return s;
  }
}

// Each operation in each of the three places, the others KEEP: sfail with a
// failing stencil test, dpfail with a failing depth test, dppass otherwise.
TEST_F(Stencil, EveryOperationInEveryOutcomeSaturatesOrWraps) {
  const std::vector<uint8_t> values = {0, 1, 127, 128, 254, 255, 77, 200};
  const GLenum ops[] = {GL_KEEP, GL_ZERO,   GL_REPLACE,   GL_INCR,
                        GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
  glEnable(GL_DEPTH_TEST);
  for (int outcome = 0; outcome < 3; ++outcome) {
    for (GLenum op : ops) {
      FillColumns(values);
      GLenum o[3] = {GL_KEEP, GL_KEEP, GL_KEEP};
      o[outcome] = op;
      glStencilOp(o[0], o[1], o[2]);
      glStencilFunc(outcome == 0 ? GL_NEVER : GL_ALWAYS, 77, 0xff);
      glDepthFunc(outcome == 1 ? GL_NEVER : GL_ALWAYS);
      DrawAll();
      const std::vector<uint8_t> s = ReadStencil();
      for (int x = 0; x < kW; ++x) {
        const uint8_t v = values[x % values.size()];
        ASSERT_EQ(s[3 * kW + x], Apply(op, v, 77)) << "outcome " << outcome << " op 0x" << std::hex
                                                   << op << " from " << std::dec << int{v};
      }
      EXPECT_EQ(Drawn(0, 0), outcome == 2);
    }
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(Stencil, WritemaskLimitsUpdates) {
  FillColumns({0xa5});
  glStencilMask(0x0f);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glStencilFunc(GL_ALWAYS, 0, 0);
  DrawAll();
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 0xaa);  // low nibble of ~0xa5, high of 0xa5
  glStencilMask(0);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  DrawAll();
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 0xaa);
}

TEST_F(Stencil, DisabledTestNeitherTestsNorWrites) {
  FillColumns({5});
  glDisable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xff);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  DrawAll();
  EXPECT_TRUE(Drawn(4, 4));
  for (uint8_t s : ReadStencil()) ASSERT_EQ(s, 5);
}

// §4.1.5: a fragment failing the stencil test is discarded before the depth
// test, so the depth buffer keeps its value.
TEST_F(Stencil, FailingFragmentsDoNotReachTheDepthBuffer) {
  glClearDepth(1.0);
  FillColumns({1, 2});
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  DrawAll(0.5f);  // window z 0.25 where it passes
  std::vector<float> depth(kW, -1.0f);
  glReadPixels(0, 2, kW, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  for (int x = 0; x < kW; ++x) {
    EXPECT_NEAR(depth[x], x % 2 == 0 ? 0.25f : 1.0f, 1e-6) << "column " << x;
    EXPECT_EQ(Drawn(x, 2), x % 2 == 0);
  }
}

TEST_F(Stencil, OcclusionQueriesCountFragmentsPassingBothTests) {
  FillColumns({1, 2, 2, 2});
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glStencilFunc(GL_EQUAL, 2, 0xff);
  GLuint q = 0;
  glGenQueries(1, &q);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  DrawAll();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint passed = 0;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &passed);
  EXPECT_EQ(passed, static_cast<GLuint>(3 * kW / 4 * kH));
  glBeginQuery(GL_SAMPLES_PASSED, q);
  DrawAll();  // the same depths: LESS fails everywhere
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &passed);
  EXPECT_EQ(passed, 0u);
  glDeleteQueries(1, &q);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Points, lines and bitmaps go through the same fragment operations.
TEST_F(Stencil, PointsLinesAndBitmapsAreTested) {
  FillColumns({0, 1});
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glColor3f(1, 0, 0);
  glBegin(GL_POINTS);
  glVertex2f(2.5f, 1.5f);
  glVertex2f(3.5f, 1.5f);
  glEnd();
  glBegin(GL_LINES);
  glVertex2f(0, 4.5f);
  glVertex2f(kW, 4.5f);
  glEnd();
  const GLubyte bits[2] = {0xff, 0xff};
  glRasterPos2i(0, 6);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBitmap(16, 1, 0, 0, 0, 0, bits);
  EXPECT_FALSE(Drawn(2, 1));
  EXPECT_TRUE(Drawn(3, 1));
  for (int x = 0; x < kW; ++x) {
    EXPECT_EQ(Drawn(x, 4), x % 2 == 1) << "line, column " << x;
    EXPECT_EQ(Drawn(x, 6), x % 2 == 1) << "bitmap, column " << x;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §5.4: the four commands are compiled, not executed, in COMPILE mode.
TEST_F(Stencil, CommandsAreCompiledIntoLists) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glStencilFunc(GL_NOTEQUAL, 9, 0x3f);
  glStencilOp(GL_ZERO, GL_INCR, GL_DECR);
  glStencilMask(0x7);
  glClearStencil(4);
  glEnable(GL_STENCIL_TEST);
  glEndList();
  EXPECT_EQ(GetInt(GL_STENCIL_FUNC), GL_ALWAYS);
  EXPECT_EQ(GetInt(GL_STENCIL_WRITEMASK), 0xff);
  EXPECT_EQ(GetInt(GL_STENCIL_CLEAR_VALUE), 0);
  EXPECT_EQ(glIsEnabled(GL_STENCIL_TEST), GL_FALSE);
  glCallList(list);
  EXPECT_EQ(GetInt(GL_STENCIL_FUNC), GL_NOTEQUAL);
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 9);
  EXPECT_EQ(GetInt(GL_STENCIL_VALUE_MASK), 0x3f);
  EXPECT_EQ(GetInt(GL_STENCIL_FAIL), GL_ZERO);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_FAIL), GL_INCR);
  EXPECT_EQ(GetInt(GL_STENCIL_PASS_DEPTH_PASS), GL_DECR);
  EXPECT_EQ(GetInt(GL_STENCIL_WRITEMASK), 0x7);
  EXPECT_EQ(GetInt(GL_STENCIL_CLEAR_VALUE), 4);
  EXPECT_EQ(glIsEnabled(GL_STENCIL_TEST), GL_TRUE);
  // A bad enum compiled is an error of the list's execution.
  glNewList(list, GL_COMPILE);
  glStencilFunc(GL_KEEP, 0, 0);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glCallList(list);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDeleteLists(list, 1);
}

TEST_F(Stencil, ReadPixelsConvertsToEveryType) {
  FillColumns({0, 1, 127, 128, 200, 255, 3, 2});
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<GLbyte> b(kW);
  glReadPixels(0, 0, kW, 1, GL_STENCIL_INDEX, GL_BYTE, b.data());
  std::vector<GLushort> us(kW);
  glReadPixels(0, 0, kW, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, us.data());
  std::vector<GLshort> ss(kW);
  glReadPixels(0, 0, kW, 1, GL_STENCIL_INDEX, GL_SHORT, ss.data());
  std::vector<GLuint> ui(kW);
  glReadPixels(0, 0, kW, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, ui.data());
  std::vector<GLint> si(kW);
  glReadPixels(0, 0, kW, 1, GL_STENCIL_INDEX, GL_INT, si.data());
  std::vector<GLfloat> f(kW);
  glReadPixels(0, 0, kW, 1, GL_STENCIL_INDEX, GL_FLOAT, f.data());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  const int expected[8] = {0, 1, 127, 128, 200, 255, 3, 2};
  for (int x = 0; x < kW; ++x) {
    const int v = expected[x % 8];
    EXPECT_EQ(b[x], v & 0x7f) << x;  // table 4.6: signed bytes keep 7 bits
    EXPECT_EQ(us[x], v) << x;
    EXPECT_EQ(ss[x], v) << x;
    EXPECT_EQ(ui[x], static_cast<GLuint>(v)) << x;
    EXPECT_EQ(si[x], v) << x;
    EXPECT_EQ(f[x], static_cast<float>(v)) << x;
  }
}

TEST_F(Stencil, ReadPixelsHonoursPackStateAndBitmaps) {
  FillColumns({0, 1, 127, 128, 200, 255, 3, 2});
  // Shorts, swapped, rows of 5 at alignment 8 (10 bytes padded to 16), 1 row skipped.
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_ROW_LENGTH, 5);
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  std::vector<uint8_t> out(64, 0xcc);
  glReadPixels(2, 0, 3, 2, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, out.data());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(out[15], 0xcc);
  const uint8_t row[6] = {0, 127, 0, 128, 0, 200};
  for (int r = 1; r <= 2; ++r) {
    for (int i = 0; i < 6; ++i) EXPECT_EQ(out[16 * r + i], row[i]) << r << "," << i;
    EXPECT_EQ(out[16 * r + 6], 0xcc);
  }
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // BITMAP: the low bit of each index; columns 0..7 hold 0,1,127,128,200,255,3,2.
  uint8_t bits[3] = {0xff, 0xff, 0xff};
  glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_BITMAP, bits);
  EXPECT_EQ(bits[0], 0x66);  // 0 1 1 0 0 1 1 0, first pixel in bit 7
  EXPECT_EQ(bits[1], 0xff);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 4);
  bits[0] = 0x00;
  bits[1] = 0x00;
  glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_BITMAP, bits);
  EXPECT_EQ(bits[0], 0x60);  // pixels 0-3 in bits 4-7: 0 1 1 0
  EXPECT_EQ(bits[1], 0x06);  // pixels 4-7 in bits 0-3: 0 1 1 0
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, bits);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

class NoStencil : public Stencil {
 protected:
  NoStencil() : Stencil(0) {}
};

// §4.1.5: without a stencil buffer the test always passes and nothing is written.
TEST_F(NoStencil, TestPassesAndReadbackIsAnError) {
  EXPECT_EQ(GetInt(GL_STENCIL_BITS), 0);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 1, 0xff);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  DrawAll();
  EXPECT_TRUE(Drawn(3, 3));
  EXPECT_EQ(GetInt(GL_STENCIL_REF), 0);  // clamped to [0, 2^0 - 1]
  EXPECT_GL_ERROR(GL_NO_ERROR);
  uint8_t s[4] = {0xee, 0xee, 0xee, 0xee};
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(s[0], 0xee);
}

// OSMesa: every request of stencil bits gets 8 (as Mesa), through both
// creation calls; the buffer follows the colour buffer's size.
TEST(OSMesaStencil, RequestsRoundToEightBitsAndResize) {
  std::vector<uint8_t> buf(64 * 64 * 4);
  OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 16, 1, 0, nullptr);
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
  EXPECT_EQ(GetInt(GL_STENCIL_BITS), 8);
  glClearStencil(9);
  glClear(GL_STENCIL_BUFFER_BIT);
  ASSERT_EQ(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 64, 64), GL_TRUE);
  glClearStencil(7);
  glClear(GL_STENCIL_BUFFER_BIT);
  uint8_t corner = 0;
  glReadPixels(63, 63, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &corner);
  EXPECT_EQ(corner, 7);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_STENCIL_BITS, 4, 0};
  OSMesaContext b = OSMesaCreateContextAttribs(attribs, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(b, buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
  EXPECT_EQ(GetInt(GL_STENCIL_BITS), 8);
  EXPECT_EQ(GetInt(GL_DEPTH_BITS), 0);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
  EXPECT_EQ(GetInt(GL_STENCIL_BITS), 8);  // Mesa's default
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  for (OSMesaContext ctx : {a, b, c}) OSMesaDestroyContext(ctx);
}

}  // namespace
}  // namespace utahgl_test
