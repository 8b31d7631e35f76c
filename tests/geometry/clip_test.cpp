// §2.12 clipping: shared edges clip to identical vertices, the guard band,
// non-finite and huge coordinates, lines and points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "geometry/clip.h"
#include "raster/raster.h"

namespace utahgl::geometry {
namespace {

const std::array<int, 4> kViewport{0, 0, 100, 100};

ClipVertex vertex(const glm::vec4& position, const glm::vec4& color = glm::vec4(1.0f)) {
  ClipVertex v;
  v.position = position;
  v.primary = color;
  return v;
}

uint8_t codes(const ClipPlanes& p, std::initializer_list<glm::vec4> vs) {
  uint8_t c = 0;
  for (const glm::vec4& v : vs) c |= clip_code(p, v);
  return c;
}

bool same_bits(const ClipVertex& a, const ClipVertex& b) {
  return std::memcmp(&a, &b, sizeof(ClipVertex)) == 0;
}

bool contains(const ClipPolygon& polygon, const ClipVertex& v) {
  for (int i = 0; i < polygon.n; ++i)
    if (same_bits(polygon.v[i], v)) return true;
  return false;
}

ClipPolygon triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
  ClipPolygon p;
  p.v[0] = a;
  p.v[1] = b;
  p.v[2] = c;
  p.n = 3;
  return p;
}

TEST(Clip, CodesInsideGuardBandAreZero) {
  const ClipPlanes p = make_clip_planes(kViewport);
  // x_ndc = 1.5 is 25 pixels right of the viewport: inside the guard band.
  EXPECT_EQ(clip_code(p, {1.5f, -1.5f, 0.0f, 1.0f}), 0);
  // 1000 * 50 + 50 pixels is beyond it.
  EXPECT_EQ(clip_code(p, {1000.0f, 0.0f, 0.0f, 1.0f}), kClipRight);
  EXPECT_EQ(clip_code(p, {0.0f, -1000.0f, 0.0f, 1.0f}), kClipBottom);
  EXPECT_EQ(clip_code(p, {0.0f, 0.0f, -2.0f, 1.0f}), kClipNear);
  EXPECT_EQ(clip_code(p, {0.0f, 0.0f, 2.0f, 1.0f}), kClipFar);
  EXPECT_EQ(clip_code(p, {0.0f, 0.0f, 0.0f, 0.0f}), kClipW);
  EXPECT_EQ(clip_code(p, {std::nanf(""), 0.0f, 0.0f, 1.0f}), kClipNonFinite);
  EXPECT_EQ(clip_code(p, {0.0f, std::numeric_limits<float>::infinity(), 0.0f, 1.0f}),
            kClipNonFinite);
}

TEST(Clip, NearPlaneInterpolatesAttributes) {
  const ClipPlanes p = make_clip_planes(kViewport);
  ClipPolygon poly =
      triangle(vertex({0, 0, 0, 1}, {0, 0, 0, 1}), vertex({1, 0, -3, 1}, {1, 1, 1, 1}),
               vertex({0, 1, 0, 1}, {0, 0, 0, 1}));
  ASSERT_TRUE(clip_polygon(p, kClipNear, poly));
  ASSERT_EQ(poly.n, 4);
  for (int i = 0; i < poly.n; ++i) EXPECT_GE(poly.v[i].position.z, -poly.v[i].position.w);
  // The edge (0,0,0) -> (1,0,-3) crosses z = -1 a third of the way along.
  bool found = false;
  for (int i = 0; i < poly.n; ++i) {
    const ClipVertex& v = poly.v[i];
    if (v.position.y == 0.0f && v.position.x > 0.0f) {
      EXPECT_NEAR(v.position.x, 1.0f / 3.0f, 1e-6f);
      EXPECT_NEAR(v.primary.r, 1.0f / 3.0f, 1e-6f);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

// The segment AB clipped alone must appear, bit for bit, in both triangles
// sharing it, whatever the planes and the direction each traverses it in.
TEST(Clip, SharedEdgeClipsToIdenticalVertices) {
  const ClipPlanes p = make_clip_planes(kViewport);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> xy(-2000.0f, 2000.0f), z(-5.0f, 5.0f), w(-2.0f, 4.0f);
  std::uniform_real_distribution<float> c(0.0f, 1.0f);
  int checked = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    auto random_vertex = [&] {
      return vertex({xy(rng), xy(rng), z(rng), w(rng)}, {c(rng), c(rng), c(rng), c(rng)});
    };
    const ClipVertex a = random_vertex(), b = random_vertex();
    const ClipVertex d = random_vertex(), e = random_vertex();
    ClipVertex sa = a, sb = b;
    if (!clip_line(p, codes(p, {a.position, b.position}), sa, sb)) continue;
    ClipPolygon t1 = triangle(a, b, d), t2 = triangle(b, a, e);
    if (!clip_polygon(p, codes(p, {a.position, b.position, d.position}), t1)) continue;
    if (!clip_polygon(p, codes(p, {b.position, a.position, e.position}), t2)) continue;
    EXPECT_TRUE(contains(t1, sa) && contains(t1, sb)) << "iteration " << iter;
    EXPECT_TRUE(contains(t2, sa) && contains(t2, sb)) << "iteration " << iter;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Clip, GuardBandClippingStaysInsideTheBand) {
  const ClipPlanes p = make_clip_planes(kViewport);
  ClipPolygon poly =
      triangle(vertex({-1e30f, -1, 0, 1}), vertex({1e30f, -1, 0, 1}), vertex({0, 1e30f, 0, 1}));
  ASSERT_TRUE(clip_polygon(
      p, codes(p, {poly.v[0].position, poly.v[1].position, poly.v[2].position}), poly));
  const float limit = 1.0f + 2.0f * raster::kGuardBand / 100.0f;
  for (int i = 0; i < poly.n; ++i) {
    const glm::vec4& v = poly.v[i].position;
    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
    EXPECT_LE(std::abs(v.x / v.w), limit * 1.0001f);
    EXPECT_LE(std::abs(v.y / v.w), limit * 1.0001f);
  }
}

TEST(Clip, TriangleBehindTheEyeIsRemoved) {
  const ClipPlanes p = make_clip_planes(kViewport);
  ClipPolygon poly = triangle(vertex({0, 0, 0, -1}), vertex({1, 0, 0, -1}), vertex({0, 1, 0, -2}));
  EXPECT_FALSE(clip_polygon(
      p, codes(p, {poly.v[0].position, poly.v[1].position, poly.v[2].position}), poly));
}

TEST(Clip, LineAgainstNearAndFar) {
  const ClipPlanes p = make_clip_planes(kViewport);
  ClipVertex a = vertex({0, 0, -3, 1}, {0, 0, 0, 0}), b = vertex({0, 0, 3, 1}, {1, 1, 1, 1});
  ASSERT_TRUE(clip_line(p, kClipNear | kClipFar, a, b));
  EXPECT_FLOAT_EQ(a.position.z, -1.0f);
  EXPECT_FLOAT_EQ(b.position.z, 1.0f);
  EXPECT_NEAR(a.primary.r, 1.0f / 3.0f, 1e-6f);
  EXPECT_NEAR(b.primary.r, 2.0f / 3.0f, 1e-6f);

  ClipVertex c = vertex({0, 0, -3, 1}), d = vertex({0, 0, -2, 1});
  EXPECT_FALSE(clip_line(p, kClipNear, c, d));
}

TEST(Clip, PointsOutsideTheVolumeAreCulled) {
  EXPECT_TRUE(point_inside({0.5f, -0.5f, 0.9f, 1.0f}));
  EXPECT_TRUE(point_inside({1.0f, 1.0f, 1.0f, 1.0f}));
  EXPECT_FALSE(point_inside({1.01f, 0.0f, 0.0f, 1.0f}));  // no guard band for points
  EXPECT_FALSE(point_inside({0.0f, 0.0f, -1.5f, 1.0f}));
  EXPECT_FALSE(point_inside({0.0f, 0.0f, 0.0f, 0.0f}));
  EXPECT_FALSE(point_inside({0.0f, 0.0f, 0.0f, -1.0f}));
  EXPECT_FALSE(point_inside({std::nanf(""), 0.0f, 0.0f, 1.0f}));
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(point_inside({0.0f, 0.0f, 0.0f, inf}));
}

}  // namespace
}  // namespace utahgl::geometry
