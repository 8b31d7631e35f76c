// §3.2.1, §3.3.3, §3.4.4, §3.5.6, §4.1.3: rasterization into a 4-sample
// framebuffer: coverage at the standard sample positions, resolved by averaging;
// MULTISAMPLE off, sample coverage, alpha to coverage, per-sample depth, clears.
#include <gtest/gtest.h>

#include "framebuffer/clear.h"
#include "framebuffer/multisample.h"
#include "raster/draw_state.h"
#include "raster/test_framebuffer.h"

namespace utahgl::testing {
namespace {

constexpr glm::vec4 kWhite{1.0f};

struct Multisampled : TestFramebuffer {
  Multisampled() : TestFramebuffer(32, 32) {
    allocate_samples(fb, kMultisampleSamples);
    ctx.scissor.scissor_box = {0, 0, 32, 32};
  }
  // Red of the resolved pixel.
  int red(int x, int y) {
    resolve(&fb);
    return pixel(x, y)[0];
  }
  void rect(float x0, float y0, float x1, float y1, float z = 0.5f, glm::vec4 c = kWhite) {
    rectangle(raster::prepare(ctx), x0, y0, x1, y1, z, c);
  }
};

TEST(Multisample, PlanesFollowTheFramebuffer) {
  Multisampled m;
  EXPECT_EQ(m.fb.samples, 4);
  ASSERT_TRUE(m.fb.multisample);
  for (int s = 0; s < 4; ++s) {
    const Framebuffer& p = m.fb.multisample->planes[s];
    EXPECT_EQ(p.width, 32);
    EXPECT_EQ(p.depth.bits, 24);
    EXPECT_EQ(p.sample_index, s);
    EXPECT_EQ(p.samples, 0);
  }
  allocate_samples(m.fb, 0);
  EXPECT_EQ(m.fb.samples, 0);
  EXPECT_FALSE(m.fb.multisample);
}

// The standard positions: x 0.375, 0.875, 0.125, 0.625 and, y up, 0.875, 0.625, 0.375, 0.125.
TEST(Multisample, EdgesCoverTheSamplesOnTheirSide) {
  Multisampled m;
  m.rect(0, 0, 10.5f, 20);  // x < 10.5: samples 0 and 2 of pixel column 10
  EXPECT_EQ(m.red(9, 5), 255);
  EXPECT_EQ(m.red(10, 5), 128);
  EXPECT_EQ(m.red(11, 5), 0);
  Multisampled h;
  h.rect(0, 0, 20, 5.3f);  // y < 5.3: sample 3 of row 5
  EXPECT_EQ(h.red(3, 4), 255);
  EXPECT_EQ(h.red(3, 5), 64);
  Multisampled g;
  g.rect(0, 0, 20, 5.7f);  // y < 5.7: samples 1, 2 and 3
  EXPECT_EQ(g.red(3, 5), 191);
}

// §3.2.1: with MULTISAMPLE off, each pixel's single-sample fragment goes to every sample.
TEST(Multisample, OffGivesSingleSampleFragmentsToEverySample) {
  Multisampled m;
  m.ctx.multisample.multisample = false;
  m.rect(0, 0, 10.5f, 5.3f);
  for (int x = 8; x < 12; ++x)
    for (int y = 3; y < 7; ++y) {
      const int r = m.red(x, y);
      EXPECT_TRUE(r == 0 || r == 255) << x << "," << y << ": " << r;
    }
  EXPECT_EQ(m.red(10, 5), 0);  // the centre (10.5, 5.5) lies outside
  EXPECT_EQ(m.red(9, 4), 255);
}

// §4.1.3: SAMPLE_COVERAGE keeps the first floor(value × 4) samples, or the others inverted.
TEST(Multisample, SampleCoverageMasksSamples) {
  Multisampled m;
  m.ctx.multisample.sample_coverage = true;
  m.ctx.multisample.sample_coverage_value = 0.5f;
  m.rect(0, 0, 16, 32);
  EXPECT_EQ(m.red(4, 4), 128);
  m.ctx.multisample.sample_coverage_invert = true;
  m.rect(0, 0, 8, 32);
  EXPECT_EQ(m.red(4, 4), 255);
  EXPECT_EQ(m.red(12, 4), 128);
  m.ctx.multisample.sample_coverage_value = 0.2f;  // floor(0.8) = 0 samples, inverted: all
  m.rect(16, 0, 32, 32);
  EXPECT_EQ(m.red(20, 4), 255);
  // No effect with MULTISAMPLE off.
  Multisampled off;
  off.ctx.multisample.multisample = false;
  off.ctx.multisample.sample_coverage = true;
  off.ctx.multisample.sample_coverage_value = 0.25f;
  off.rect(0, 0, 16, 32);
  EXPECT_EQ(off.red(4, 4), 255);
}

// §4.1.3: alpha to coverage keeps sample s while alpha > s / 4 (as llvmpipe); alpha to one.
TEST(Multisample, AlphaToCoverageAndToOne) {
  Multisampled m;
  m.ctx.multisample.sample_alpha_to_coverage = true;
  m.rect(0, 0, 8, 32, 0.5f, glm::vec4(1, 1, 1, 0.6f));   // samples 0, 1, 2
  m.rect(8, 0, 16, 32, 0.5f, glm::vec4(1, 1, 1, 0.2f));  // sample 0
  EXPECT_EQ(m.red(4, 4), 191);
  EXPECT_EQ(m.red(12, 4), 64);
  EXPECT_EQ(m.pixel(4, 4)[3], 115);  // (3 × 153 + 0 + 2) / 4: the alpha written is the fragment's
  m.ctx.multisample.sample_alpha_to_one = true;
  m.rect(16, 0, 24, 32, 0.5f, glm::vec4(1, 1, 1, 0.6f));
  EXPECT_EQ(m.red(20, 4), 191);
  EXPECT_EQ(m.pixel(20, 4)[3], 191);  // three samples of alpha 1
}

// Depth is tested per sample: a nearer rectangle over half a pixel's samples.
TEST(Multisample, DepthTestPerSample) {
  Multisampled m;
  m.ctx.depth.depth_test = true;
  m.rect(0, 0, 32, 32, 0.5f, glm::vec4(0, 0, 0, 1));
  m.rect(0, 0, 10.5f, 32, 0.7f);  // behind: nothing
  EXPECT_EQ(m.red(5, 5), 0);
  m.rect(0, 0, 10.5f, 32, 0.3f);
  EXPECT_EQ(m.red(10, 5), 128);
  m.rect(0, 0, 32, 32, 0.4f, glm::vec4(0, 0, 0, 1));  // covers only the samples at 0.5
  EXPECT_EQ(m.red(10, 5), 128);
  EXPECT_EQ(m.red(12, 5), 0);
}

// §3.3.3: a point covers the samples within the circle of its size.
TEST(Multisample, PointsAreDiscs) {
  Multisampled m;
  raster::Vertex v = vertex(20.5f, 20.5f);
  v.point_size = 4.0f;
  raster::point(raster::prepare(m.ctx), v);
  EXPECT_EQ(m.red(20, 20), 255);
  EXPECT_EQ(m.red(22, 20), 128);  // samples 0 and 2 lie within 2 of the centre
  EXPECT_EQ(m.red(22, 22), 0);    // the corner of the point's square
  EXPECT_EQ(m.red(19, 20), 255);
  EXPECT_EQ(m.red(18, 20), 128);  // samples 1 and 3
}

// §3.4.4: a line covers the samples of its rectangle (width 1 here).
TEST(Multisample, LinesAreRectangles) {
  Multisampled m;
  raster::line(raster::prepare(m.ctx), vertex(5, 30), vertex(25, 30));
  EXPECT_EQ(m.red(10, 29), 128);  // y > 29.5: samples 0 and 1
  EXPECT_EQ(m.red(10, 30), 128);  // y < 30.5: samples 2 and 3
  EXPECT_EQ(m.red(10, 28), 0);
  EXPECT_EQ(m.red(4, 30), 0);
  EXPECT_EQ(m.red(25, 30), 0);
}

// §4.2.3: a clear reaches every sample (inside the scissor box only).
TEST(Multisample, ClearReachesEverySample) {
  Multisampled m;
  m.rect(0, 0, 10.5f, 32);
  m.ctx.color_buffer.color_clear_value = glm::vec4(0.0f, 0, 0, 1);
  m.ctx.scissor.scissor_test = true;
  m.ctx.scissor.scissor_box = {0, 0, 32, 16};
  clear(m.ctx, GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(m.red(10, 5), 0);
  EXPECT_EQ(m.red(10, 20), 128);
  for (const Framebuffer& p : m.fb.multisample->planes)
    EXPECT_EQ(pixel_address(p.color, 5, 5)[0], 0);
}

}  // namespace
}  // namespace utahgl::testing
