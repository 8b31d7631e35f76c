// Coverage: the fill rule, llvmpipe's pixels for triangles, lines and points,
// and safety with degenerate and non-finite input. A counting fragment path
// records every pixel rasterization hands over.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "raster/draw_state.h"
#include "raster/raster.h"

namespace utahgl::raster {
namespace {

constexpr int kSize = 64;

struct Counter {
  std::vector<int> count = std::vector<int>(kSize * kSize, 0);
  int outside = 0;  // pixels handed over outside the bounds
};

Counter* counter = nullptr;

void count_block(const fragment::Target&, const fragment::Attributes&, int x, int y,
                 uint64_t mask) {
  for (int bit = 0; bit < 64; ++bit) {
    if (!((mask >> bit) & 1)) continue;
    const int px = x + bit % 8, py = y + bit / 8;
    if (px < 0 || px >= kSize || py < 0 || py >= kSize) {
      ++counter->outside;
    } else {
      ++counter->count[py * kSize + px];
    }
  }
}

class CoverageTest : public ::testing::Test {
 protected:
  CoverageTest() {
    counter = &counts_;
    ds_.shade = &count_block;
    ds_.bounds = {0, 0, kSize, kSize};
    ds_.framebuffer_height = kSize;
  }
  ~CoverageTest() override { counter = nullptr; }

  std::set<std::pair<int, int>> covered() const {
    std::set<std::pair<int, int>> out;
    for (int i = 0; i < kSize * kSize; ++i) {
      if (counts_.count[i] > 0) out.insert({i % kSize, i / kSize});
    }
    return out;
  }
  int total() const {
    int sum = 0;
    for (int c : counts_.count) sum += c;
    return sum;
  }

  Counter counts_;
  DrawState ds_;
};

Vertex at(float x, float y) {
  Vertex v;
  v.x = x;
  v.y = y;
  return v;
}

// A mesh of quads split into two triangles each, with random diagonals and
// windings, whose outline is the whole 64x64 square: each pixel once.
void draw_mesh(const DrawState& ds, std::mt19937& rng, bool on_centres) {
  constexpr int kCells = 8;
  constexpr float kCell = static_cast<float>(kSize) / kCells;
  std::uniform_int_distribution<int> jitter(-400, 400);  // in 1/256 pixel: quads stay convex
  std::uniform_int_distribution<int> coin(0, 1);
  float gx[kCells + 1][kCells + 1], gy[kCells + 1][kCells + 1];
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      float x = i * kCell, y = j * kCell;
      const bool edge_x = i == 0 || i == kCells, edge_y = j == 0 || j == kCells;
      if (on_centres) {
        // Interior vertices on pixel centres: many edges pass through centres.
        if (!edge_x) x += 0.5f + static_cast<float>(coin(rng));
        if (!edge_y) y += 0.5f - static_cast<float>(coin(rng));
      } else {
        if (!edge_x) x += jitter(rng) / 256.0f;
        if (!edge_y) y += jitter(rng) / 256.0f;
      }
      gx[j][i] = x;
      gy[j][i] = y;
    }
  }
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      Vertex a = at(gx[j][i], gy[j][i]), b = at(gx[j][i + 1], gy[j][i + 1]);
      Vertex c = at(gx[j + 1][i + 1], gy[j + 1][i + 1]), d = at(gx[j + 1][i], gy[j + 1][i]);
      if (coin(rng)) {  // the other diagonal
        std::swap(a, b);
        std::swap(b, c);
        std::swap(c, d);
      }
      if (coin(rng)) {
        triangle(ds, a, b, c);
      } else {
        triangle(ds, c, b, a);
      }
      triangle(ds, a, c, d);
    }
  }
}

TEST_F(CoverageTest, SharedEdgesCoverEachPixelExactlyOnce) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 40; ++trial) {
    counts_ = Counter();
    draw_mesh(ds_, rng, trial % 2 == 0);
    for (int i = 0; i < kSize * kSize; ++i) {
      ASSERT_EQ(counts_.count[i], 1) << "pixel " << i % kSize << "," << i / kSize;
    }
    ASSERT_EQ(counts_.outside, 0);
  }
}

TEST_F(CoverageTest, FanAroundAPixelCentreDrawsNoPixelTwice) {
  constexpr int kSpokes = 37;
  const float cx = 32.5f, cy = 32.5f;
  for (int k = 0; k < kSpokes; ++k) {
    const float a0 = 2.0f * 3.14159265f * k / kSpokes, a1 = 2.0f * 3.14159265f * (k + 1) / kSpokes;
    // Rim vertices rounded to pixel centres, so spokes run through centres.
    const Vertex p =
        at(std::round(cx + 25 * std::cos(a0)) + 0.5f, std::round(cy + 25 * std::sin(a0)) + 0.5f);
    const Vertex q =
        at(std::round(cx + 25 * std::cos(a1)) + 0.5f, std::round(cy + 25 * std::sin(a1)) + 0.5f);
    triangle(ds_, at(cx, cy), p, q);
  }
  for (int c : counts_.count) ASSERT_LE(c, 1);
  EXPECT_EQ(counts_.count[32 * kSize + 32], 1);  // the shared centre belongs to one triangle
}

TEST_F(CoverageTest, HugeTrianglesSharingEdgesCoverEachPixelOnce) {
  // Edges thousands of pixels long take the 64-bit path through straddled blocks.
  constexpr int kSpokes = 11;
  const Vertex centre = at(31.3f, 29.7f);
  for (int k = 0; k < kSpokes; ++k) {
    const float a0 = 2.0f * 3.14159265f * k / kSpokes, a1 = 2.0f * 3.14159265f * (k + 1) / kSpokes;
    triangle(ds_, centre, at(6000 * std::cos(a0), 6000 * std::sin(a0)),
             at(6000 * std::cos(a1), 6000 * std::sin(a1)));
  }
  for (int i = 0; i < kSize * kSize; ++i) ASSERT_EQ(counts_.count[i], 1) << i;
}

// Pixel sets measured on Mesa 22.3 llvmpipe (OSMesa, bottom-up buffer).
TEST_F(CoverageTest, TriangleEdgesThroughCentresMatchLlvmpipe) {
  // Left and bottom edges are in, the hypotenuse (a right edge) is out.
  triangle(ds_, at(0.5f, 0.5f), at(8.5f, 0.5f), at(0.5f, 8.5f));
  std::set<std::pair<int, int>> expected;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8 - y; ++x) expected.insert({x, y});
  }
  EXPECT_EQ(covered(), expected);

  // The complement: the hypotenuse is now a left edge, top and right are out.
  counts_ = Counter();
  triangle(ds_, at(8.5f, 8.5f), at(0.5f, 8.5f), at(8.5f, 0.5f));
  expected.clear();
  for (int y = 1; y < 8; ++y) {
    for (int x = 8 - y; x < 8; ++x) expected.insert({x, y});
  }
  EXPECT_EQ(covered(), expected);
}

TEST_F(CoverageTest, VerticesSnapToNearestSubpixelTiesToEven) {
  // A left edge 0.5/256 right of the centre column 2 snaps back onto it (tie
  // to even) and keeps the column; 0.6/256 snaps away and loses it.
  triangle(ds_, at(2.5f + 0.5f / 256, 1.0f), at(20.0f, 1.0f), at(2.5f + 0.5f / 256, 30.0f));
  EXPECT_EQ(counts_.count[5 * kSize + 2], 1);
  counts_ = Counter();
  triangle(ds_, at(2.5f + 0.6f / 256, 1.0f), at(20.0f, 1.0f), at(2.5f + 0.6f / 256, 30.0f));
  EXPECT_EQ(counts_.count[5 * kSize + 2], 0);
}

TEST_F(CoverageTest, SubpixelShiftMovesEdgesOffCentres) {
  ds_.subpixel_shift_x = 1;  // the left edge at x = 0.5 now misses column 0
  triangle(ds_, at(0.5f, 0.5f), at(8.5f, 0.5f), at(0.5f, 8.5f));
  EXPECT_EQ(counts_.count[0], 0);
  EXPECT_EQ(counts_.count[1], 1);
}

TEST_F(CoverageTest, LinesFollowLlvmpipeDiamondExit) {
  line(ds_, at(1.5f, 1.5f), at(10.5f, 4.5f));
  const std::set<std::pair<int, int>> shallow = {{1, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 2},
                                                 {6, 3}, {7, 3}, {8, 3}, {9, 4}};
  EXPECT_EQ(covered(), shallow);

  // Horizontal: the last pixel is left out, as the diamond-exit rule wants.
  counts_ = Counter();
  line(ds_, at(1.5f, 1.5f), at(10.5f, 1.5f));
  std::set<std::pair<int, int>> horizontal;
  for (int x = 1; x < 10; ++x) horizontal.insert({x, 1});
  EXPECT_EQ(covered(), horizontal);

  // Vertical, drawn downwards.
  counts_ = Counter();
  line(ds_, at(3.5f, 9.5f), at(3.5f, 2.5f));
  std::set<std::pair<int, int>> vertical;
  for (int y = 3; y <= 9; ++y) vertical.insert({3, y});
  EXPECT_EQ(covered(), vertical);

  // A y-major line with a tie at (43, 22) resolved as llvmpipe does.
  counts_ = Counter();
  line(ds_, at(30.5f, 9.5f), at(55.5f, 35.5f));
  EXPECT_EQ(counts_.count[22 * kSize + 43], 1);
  EXPECT_EQ(counts_.count[22 * kSize + 42], 0);
}

TEST_F(CoverageTest, LineStripsDrawSharedEndpointsOnce) {
  const Vertex p[] = {at(3.5f, 3.5f), at(20.25f, 7.75f), at(12.0f, 30.0f), at(40.5f, 33.5f)};
  for (int i = 0; i + 1 < 4; ++i) line(ds_, p[i], p[i + 1]);
  for (int c : counts_.count) EXPECT_LE(c, 1);
}

TEST_F(CoverageTest, PointsTakeThePixelContainingThem) {
  point(ds_, at(3.0f, 3.0f));
  point(ds_, at(2.999f, 5.5f));                  // snaps to 3.0
  point(ds_, at(24.498046875f, 62.998046875f));  // a tie in y, rounded in the top-down frame
  EXPECT_EQ(counts_.count[3 * kSize + 3], 1);
  EXPECT_EQ(counts_.count[5 * kSize + 3], 1);
  EXPECT_EQ(counts_.count[62 * kSize + 24], 1);
  EXPECT_EQ(total(), 3);
}

TEST_F(CoverageTest, DegenerateTrianglesDrawNothing) {
  triangle(ds_, at(1.5f, 1.5f), at(1.5f, 1.5f), at(9.5f, 3.5f));            // repeated vertex
  triangle(ds_, at(1.5f, 1.5f), at(5.5f, 5.5f), at(9.5f, 9.5f));            // collinear
  triangle(ds_, at(10.0f, 10.0f), at(10.001f, 10.0f), at(10.0f, 10.001f));  // below a sub-pixel
  line(ds_, at(4.25f, 4.25f), at(4.25f, 4.25f));
  EXPECT_EQ(total(), 0);
}

TEST_F(CoverageTest, NonFiniteAndHugeCoordinatesAreDroppedOrClipped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float values[] = {nan, inf, -inf, 1e30f, -1e30f, 3e9f, -2e7f, kGuardBand, -kGuardBand};
  for (float v : values) {
    triangle(ds_, at(v, 10.0f), at(30.0f, 10.0f), at(20.0f, 40.0f));
    triangle(ds_, at(10.0f, v), at(v, v), at(20.0f, 40.0f));
    line(ds_, at(v, 5.0f), at(20.0f, 30.0f));
    line(ds_, at(5.0f, 5.0f), at(20.0f, v));
    point(ds_, at(v, 5.0f));
  }
  EXPECT_EQ(counts_.outside, 0);
  // Guard-band-sized triangles still cover the bounds, and only them.
  counts_ = Counter();
  triangle(ds_, at(-kGuardBand, -kGuardBand), at(kGuardBand, -kGuardBand), at(0.0f, kGuardBand));
  EXPECT_EQ(counts_.outside, 0);
  EXPECT_EQ(total(), kSize * kSize);
}

TEST_F(CoverageTest, NothingIsDrawnOutsideTheBounds) {
  ds_.bounds = {5, 7, 21, 13};
  triangle(ds_, at(-100.0f, -100.0f), at(200.0f, -100.0f), at(0.0f, 200.0f));
  line(ds_, at(0.5f, 9.5f), at(60.5f, 9.5f));
  point(ds_, at(2.5f, 9.5f));
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool inside = x >= 5 && x < 21 && y >= 7 && y < 13;
      const int expected_max = inside ? 2 : 0;
      ASSERT_LE(counts_.count[y * kSize + x], expected_max) << x << "," << y;
      if (inside) {
        ASSERT_GE(counts_.count[y * kSize + x], 1) << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace utahgl::raster
