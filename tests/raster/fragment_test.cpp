// The fragment paths through prepare(): depth test and writemask, colour
// writemask, the five byte orders, conversions and interpolation; and clear.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "framebuffer/clear.h"
#include "raster/attributes.h"
#include "raster/draw_state.h"
#include "raster/raster.h"
#include "raster/test_framebuffer.h"

namespace utahgl {
namespace {

using testing::rectangle;
using testing::TestFramebuffer;
using testing::vertex;

constexpr std::array<ColorFormat, 5> kFormats = {ColorFormat::kRGBA8, ColorFormat::kBGRA8,
                                                 ColorFormat::kARGB8, ColorFormat::kRGB8,
                                                 ColorFormat::kBGR8};

bool passes(GLenum func, double incoming, double stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return incoming < stored;
    case GL_EQUAL: return incoming == stored;
    case GL_LEQUAL: return incoming <= stored;
    case GL_GREATER: return incoming > stored;
    case GL_NOTEQUAL: return incoming != stored;
    case GL_GEQUAL: return incoming >= stored;
    default: return true;
  }
}

TEST(FragmentTest, DepthFunctionsCompareIncomingWithStored) {
  for (GLenum func = GL_NEVER; func <= GL_ALWAYS; ++func) {
    for (float z : {0.25f, 0.5f, 0.75f}) {
      for (bool write : {false, true}) {
        TestFramebuffer t(16, 16);
        t.ctx.depth.depth_clear_value = 0.5;
        clear(t.ctx, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const uint32_t stored = t.depth(3, 3);
        t.ctx.depth.depth_test = true;
        t.ctx.depth.depth_func = func;
        t.ctx.depth.depth_writemask = write;
        rectangle(raster::prepare(t.ctx), 0, 0, 16, 16, z, glm::vec4(1.0f));
        const bool pass = passes(func, z, 0.5);
        SCOPED_TRACE(::testing::Message() << "func " << func << " z " << z << " write " << write);
        EXPECT_EQ(t.pixel(3, 3)[0], pass ? 255 : 0);
        const uint32_t expected = pass && write ? std::lrint(z * 16777215.0) : stored;
        EXPECT_EQ(t.depth(3, 3), expected);
      }
    }
  }
}

// §3.9: the colour sum is taken per fragment and then clamped, so it differs
// from a per-vertex sum where the sum saturates at a vertex: halfway between a
// vertex with primary = secondary = 1 and one with both 0, the sum is 1.
TEST(FragmentTest, ColorSumIsPerFragment) {
  TestFramebuffer t(64, 8);
  t.ctx.lighting.lighting = true;
  t.ctx.lighting.light_model_color_control = GL_SEPARATE_SPECULAR_COLOR;
  raster::Vertex lit[4] = {vertex(0, 0), vertex(64, 0), vertex(64, 8), vertex(0, 8)};
  for (int i : {0, 3}) lit[i].color = glm::vec4(1, 1, 1, 0.5f);
  for (int i : {1, 2}) lit[i].color = glm::vec4(0, 0, 0, 0.5f);
  for (int i : {0, 1, 2, 3}) lit[i].secondary_color = lit[i].color + glm::vec4(0, 0, 0, 0.5f);
  const raster::DrawState& ds = raster::prepare(t.ctx);
  raster::triangle(ds, lit[0], lit[1], lit[2]);
  raster::triangle(ds, lit[0], lit[2], lit[3]);
  EXPECT_EQ(t.pixel(31, 4)[0], 255);  // 2 * (1 - 31.5 / 64) clamped
  EXPECT_EQ(t.pixel(47, 4)[0], std::lrint(2 * (1 - 47.5 / 64) * 255));
  EXPECT_EQ(t.pixel(47, 4)[3], 128);  // the secondary alpha takes no part
}

TEST(FragmentTest, DisabledDepthTestLeavesTheDepthBufferAlone) {
  TestFramebuffer t(16, 16);
  t.ctx.depth.depth_test = false;
  rectangle(raster::prepare(t.ctx), 0, 0, 16, 16, 0.25f, glm::vec4(1.0f));
  EXPECT_EQ(t.pixel(5, 5)[1], 255);
  EXPECT_EQ(t.depth(5, 5), t.fb.depth.max_value());
}

TEST(FragmentTest, NearerSurfacesWinWithLess) {
  TestFramebuffer t(16, 16);
  t.ctx.depth.depth_test = true;
  const raster::DrawState& ds = raster::prepare(t.ctx);
  rectangle(ds, 0, 0, 16, 16, 0.5f, glm::vec4(1, 0, 0, 1));
  rectangle(ds, 4, 4, 12, 12, 0.75f, glm::vec4(0, 1, 0, 1));  // behind
  rectangle(ds, 8, 8, 16, 16, 0.25f, glm::vec4(0, 0, 1, 1));  // in front
  EXPECT_EQ(t.pixel(5, 5)[0], 255);
  EXPECT_EQ(t.pixel(5, 5)[1], 0);
  EXPECT_EQ(t.pixel(9, 9)[2], 255);
  EXPECT_EQ(t.pixel(9, 9)[0], 0);
}

TEST(FragmentTest, FormatsStoreChannelsInTheirByteOrder) {
  const glm::vec4 color(10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 40 / 255.0f);
  for (ColorFormat f : kFormats) {
    TestFramebuffer t(9, 5, f);
    rectangle(raster::prepare(t.ctx), 0, 0, 9, 5, 0.5f, color);
    const FormatLayout l = layout(f);
    for (int y = 0; y < 5; ++y) {
      for (int x = 0; x < 9; ++x) {  // 9 columns: the last span is cut by the buffer edge
        for (int k = 0; k < 4; ++k) {
          if (l.offset[k] >= 0) {
            ASSERT_EQ(t.pixel(x, y)[l.offset[k]], 10 * (k + 1));
          }
        }
      }
    }
  }
}

TEST(FragmentTest, ColorWritemaskKeepsMaskedChannels) {
  for (ColorFormat f : kFormats) {
    for (int mask = 0; mask < 16; ++mask) {
      TestFramebuffer t(8, 8, f);
      t.ctx.color_buffer.color_clear_value = glm::vec4(1.0f);
      clear(t.ctx, GL_COLOR_BUFFER_BIT);
      t.ctx.color_buffer.color_writemask = {(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0,
                                            (mask & 8) != 0};
      rectangle(raster::prepare(t.ctx), 0, 0, 8, 8, 0.5f, glm::vec4(0.0f));
      const FormatLayout l = layout(f);
      for (int k = 0; k < 4; ++k) {
        if (l.offset[k] < 0) continue;
        EXPECT_EQ(t.pixel(2, 6)[l.offset[k]], (mask >> k) & 1 ? 0 : 255)
            << "format " << static_cast<int>(f) << " mask " << mask << " channel " << k;
      }
    }
  }
}

TEST(FragmentTest, ColorRoundsToNearestWithTiesToEven) {
  TestFramebuffer t(8, 8);
  rectangle(raster::prepare(t.ctx), 0, 0, 8, 8, 0.5f, glm::vec4(0.5f, 0.2f, 1.0f, 0.0f));
  EXPECT_EQ(t.pixel(1, 1)[0], 128);  // 127.5
  EXPECT_EQ(t.pixel(1, 1)[1], 51);
  EXPECT_EQ(t.pixel(1, 1)[2], 255);
  EXPECT_EQ(t.pixel(1, 1)[3], 0);
}

TEST(FragmentTest, DepthConvertsToEachBufferPrecision) {
  struct Case {
    int bits;
    float z;
    uint32_t expected;
  };
  const Case cases[] = {{16, 0.5f, 32768}, {16, 1.0f, 0xffff}, {24, 0.5f, 0x800000}, {24, 0.0f, 0}};
  for (const Case& c : cases) {
    TestFramebuffer t(8, 8, ColorFormat::kRGBA8, c.bits);
    t.ctx.depth.depth_test = true;
    t.ctx.depth.depth_func = GL_ALWAYS;
    rectangle(raster::prepare(t.ctx), 0, 0, 8, 8, c.z, glm::vec4(1.0f));
    EXPECT_EQ(t.depth(4, 4), c.expected) << c.bits << " bits, z " << c.z;
  }
}

TEST(FragmentTest, SmoothColourIsPerspectiveCorrect) {
  TestFramebuffer t(64, 8);
  // A horizontal ramp whose right end is four times as far away.
  raster::Vertex a = vertex(0, 0, 0.5f, glm::vec4(0, 0, 0, 1));
  raster::Vertex b = vertex(64, 0, 0.5f, glm::vec4(1, 0, 0, 1));
  raster::Vertex c = vertex(64, 64, 0.5f, glm::vec4(1, 0, 0, 1));
  raster::Vertex d = vertex(0, 64, 0.5f, glm::vec4(0, 0, 0, 1));
  b.inv_w = c.inv_w = 0.25f;
  const raster::DrawState& ds = raster::prepare(t.ctx);
  raster::triangle(ds, a, b, c);
  raster::triangle(ds, a, c, d);
  for (int x : {7, 31, 50}) {
    const double s = (x + 0.5) / 64;                     // screen-space fraction
    const double red = s * 0.25 / ((1 - s) + s * 0.25);  // §3.5.1, eq. 3.9
    EXPECT_NEAR(t.pixel(x, 3)[0], red * 255, 0.6) << x;
  }
}

// §3.5.1 eq. 3.9 for every component of the planes, primary and secondary.
TEST(FragmentTest, PlanesInterpolatePerspectiveCorrectly) {
  raster::Vertex v0 = vertex(0, 0), v1 = vertex(40, 0), v2 = vertex(0, 40);
  v0.inv_w = 1.0f;
  v1.inv_w = 0.5f;
  v2.inv_w = 0.25f;
  v0.color = v0.secondary_color = {0, 0, 0, 1};
  v1.color = v1.secondary_color = {1, 0, 0, 1};
  v2.color = v2.secondary_color = {0, 1, 0.5f, 1};
  const double x[3] = {0, 40, 0}, y[3] = {0, 0, 40};
  const raster::Vertex* v[3] = {&v0, &v1, &v2};
  const fragment::Attributes attr = raster::triangle_attributes(x, y, v, true);
  // At screen-space barycentrics (b0, b1, b2), eq. 3.9 weighs each by 1 / w.
  const double px = 10.5, py = 12.5;
  const double b1 = px / 40, b2 = py / 40, b0 = 1 - b1 - b2;
  const double q = b0 * 1.0 + b1 * 0.5 + b2 * 0.25;
  const double s = b1 * 0.5 / q, t = b2 * 0.25 / q;
  const double inv_w = attr.inv_w.at(px, py);
  const double expected[4] = {s, t, 0.5 * t, 1.0};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(attr.color_over_w[k].at(px, py) / inv_w, expected[k], 1e-9);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(attr.secondary_over_w[k].at(px, py) / inv_w, expected[k], 1e-9);
}

TEST(FragmentTest, LineColourIsInterpolatedAlongTheLine) {
  TestFramebuffer t(64, 4);
  raster::line(raster::prepare(t.ctx), vertex(0.5f, 1.5f, 0.5f, glm::vec4(0, 0, 0, 1)),
               vertex(63.5f, 1.5f, 0.5f, glm::vec4(1, 0, 0, 1)));
  for (int x = 0; x < 63; ++x) EXPECT_NEAR(t.pixel(x, 1)[0], 255.0 * x / 63, 0.6) << x;
}

TEST(FragmentTest, TopDownBuffersAreAddressedThroughTheStride) {
  TestFramebuffer t(8, 4, ColorFormat::kRGBA8, 24, /*bottom_up=*/false);
  raster::point(raster::prepare(t.ctx), vertex(0.5f, 0.5f));
  EXPECT_EQ(t.color[3 * 8 * 4], 255);  // window row 0 is the last row in memory
  EXPECT_EQ(t.color[0], 0);
}

TEST(FragmentTest, OnlyTheViewportIsDrawn) {
  TestFramebuffer t(16, 16);
  t.ctx.transform.viewport = {4, 2, 8, 6};
  raster::triangle(raster::prepare(t.ctx), vertex(-50, -50), vertex(80, -50), vertex(0, 80));
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool inside = x >= 4 && x < 12 && y >= 2 && y < 8;
      ASSERT_EQ(t.pixel(x, y)[0], inside ? 255 : 0) << x << "," << y;
    }
  }
}

TEST(FragmentTest, NoFramebufferDrawsNothing) {
  TestFramebuffer t(8, 8);
  t.ctx.draw_framebuffer = nullptr;
  const raster::DrawState& ds = raster::prepare(t.ctx);
  raster::triangle(ds, vertex(0, 0), vertex(8, 0), vertex(0, 8));
  raster::line(ds, vertex(0, 0), vertex(8, 8));
  raster::point(ds, vertex(1, 1));
  for (uint8_t b : t.color) ASSERT_EQ(b, 0);
}

TEST(ClearTest, ColorClearHonoursTheWritemask) {
  for (ColorFormat f : kFormats) {
    TestFramebuffer t(5, 3, f);
    t.ctx.color_buffer.color_clear_value = glm::vec4(0.2f, 0.4f, 0.6f, 0.8f);
    t.ctx.color_buffer.color_writemask = {true, false, true, true};
    clear(t.ctx, GL_COLOR_BUFFER_BIT);
    const FormatLayout l = layout(f);
    for (int y = 0; y < 3; ++y) {
      for (int x = 0; x < 5; ++x) {
        EXPECT_EQ(t.pixel(x, y)[l.offset[0]], 51);
        EXPECT_EQ(t.pixel(x, y)[l.offset[1]], 0);
        EXPECT_EQ(t.pixel(x, y)[l.offset[2]], 153);
        if (l.offset[3] >= 0) {
          EXPECT_EQ(t.pixel(x, y)[l.offset[3]], 204);
        }
      }
    }
  }
}

TEST(ClearTest, DepthClearRoundsAndHonoursTheWritemask) {
  TestFramebuffer t(4, 4);
  t.ctx.depth.depth_clear_value = 0.25;
  clear(t.ctx, GL_DEPTH_BUFFER_BIT);
  EXPECT_EQ(t.depth(1, 1), 4194304u);  // 0.25 * (2^24 - 1) = 4194303.75
  t.ctx.depth.depth_clear_value = 1.0;
  t.ctx.depth.depth_writemask = false;
  clear(t.ctx, GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(t.depth(1, 1), 4194304u);
}

}  // namespace
}  // namespace utahgl
