// §3.5.1 facing from clip coordinates, and culling.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/clip.h"
#include "geometry/facing.h"
#include "geometry/viewport.h"

namespace utahgl::geometry {
namespace {

TEST(Facing, CounterClockwiseIsPositive) {
  const glm::vec4 a(0, 0, 0, 1), b(1, 0, 0, 1), c(0, 1, 0, 1);
  EXPECT_GT(orientation(a, b, c), 0.0);
  EXPECT_LT(orientation(a, c, b), 0.0);
  EXPECT_TRUE(is_front_facing(orientation(a, b, c), GL_CCW));
  EXPECT_FALSE(is_front_facing(orientation(a, b, c), GL_CW));
  EXPECT_TRUE(is_front_facing(orientation(a, c, b), GL_CW));
  // Scaling a vertex by a positive w changes nothing.
  EXPECT_GT(orientation(a * 3.0f, b, c * 0.5f), 0.0);
}

TEST(Facing, CullFaceModes) {
  EXPECT_TRUE(is_culled(GL_BACK, false));
  EXPECT_FALSE(is_culled(GL_BACK, true));
  EXPECT_TRUE(is_culled(GL_FRONT, true));
  EXPECT_FALSE(is_culled(GL_FRONT, false));
  EXPECT_TRUE(is_culled(GL_FRONT_AND_BACK, true));
  EXPECT_TRUE(is_culled(GL_FRONT_AND_BACK, false));
}

double window_area(const ClipPolygon& p, const Viewport& vp) {
  double area = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const glm::vec4 a = to_window(vp, p.v[i].position);
    const glm::vec4 b = to_window(vp, p.v[(i + 1) % p.n].position);
    area += double{a.x} * b.y - double{b.x} * a.y;
  }
  return area / 2.0;
}

// A triangle reaching behind the eye: det[x y w] has the sign of the window
// area of the part that survives clipping.
TEST(Facing, OrientationMatchesVisiblePartWhenSomeWIsNegative) {
  const glm::mat4 projection = glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 100.0f);
  TransformState t;
  t.viewport = {0, 0, 200, 200};
  const Viewport vp = make_viewport(t);
  const ClipPlanes planes = make_clip_planes(t.viewport);
  const glm::vec4 eye[][3] = {
      {{-1, -1, -5, 1}, {1, -1, -5, 1}, {0, 0.5f, 3, 1}},
      {{-1, -1, -5, 1}, {0, 0.5f, 3, 1}, {1, -1, -5, 1}},
      {{-3, 0, -2, 1}, {2, -1, 4, 1}, {0, 2, -6, 1}},
      {{0, 2, -6, 1}, {2, -1, 4, 1}, {-3, 0, -2, 1}},
  };
  for (const auto& tri : eye) {
    ClipPolygon p;
    p.n = 3;
    uint8_t codes = 0;
    for (int i = 0; i < 3; ++i) {
      p.v[i].position = projection * tri[i];
      codes |= clip_code(planes, p.v[i].position);
    }
    ASSERT_NE(codes & kClipNear, 0);
    const double o = orientation(p.v[0].position, p.v[1].position, p.v[2].position);
    ASSERT_TRUE(clip_polygon(planes, codes, p));
    const double area = window_area(p, vp);
    EXPECT_EQ(o > 0.0, area > 0.0) << "orientation " << o << ", area " << area;
  }
}

}  // namespace
}  // namespace utahgl::geometry
