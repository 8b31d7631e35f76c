// Clipping never changes how a quad or polygon is interpolated: a smooth quad
// (GL_QUADS, GL_QUAD_STRIP) or polygon that crosses a clip plane shows, inside
// the view volume, the pixels of the same primitive drawn unclipped. The
// corner colours are not affine (no plane holds them), so the two diagonals
// of a quad give different pictures and a change of diagonal shows.
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

constexpr int kSize = 64;

struct Corner {
  float x, y, z;
};

// Colours of the corners in drawing order: red, green, blue, white (and
// yellow for a fifth polygon corner).
constexpr float kColors[5][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, 0}};

class ClipDiagonal : public GLTest {
 protected:
  ClipDiagonal() : GLTest(GLTestConfig{kSize, kSize, 0, 0, 0}) {}

  // Draws `corners` (a quad A B C D or a polygon) in `mode`, smooth, after
  // `setup` chose the transformation; returns the image.
  std::vector<uint8_t> Draw(GLenum mode, const std::vector<Corner>& corners,
                            const std::function<void()>& setup) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    setup();
    // A quad strip's one quad A B C D is given as A B D C.
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(corners.size()); ++i) order.push_back(i);
    if (mode == GL_QUAD_STRIP) order = {0, 1, 3, 2};
    glBegin(mode);
    for (int i : order) {
      glColor3fv(kColors[i]);
      glVertex3f(corners[i].x, corners[i].y, corners[i].z);
    }
    glEnd();
    glFinish();
    EXPECT_GL_ERROR(GL_NO_ERROR);
    return Image();
  }
};

// Window coordinates equal object coordinates: the viewport (x, y, w, h) and
// the matching orthographic projection (exact: w and h are powers of two).
void WindowSpace(int x, int y, int w, int h, double z_near = -1, double z_far = 1) {
  glViewport(x, y, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(x, x + w, y, y + h, z_near, z_far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// The distance from (px, py) to the segment a-b.
double SegmentDistance(double px, double py, const Corner& a, const Corner& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t = ((px - a.x) * dx + (py - a.y) * dy) / (dx * dx + dy * dy);
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return std::hypot(px - (a.x + t * dx), py - (a.y + t * dy));
}

// Pixels of `clipped` and `reference` that differ by more than one level,
// counted where `compare(x, y)` holds for the pixel centre and it lies more
// than a pixel from the primitive's sides.
int Differences(const std::vector<uint8_t>& clipped, const std::vector<uint8_t>& reference,
                const std::vector<Corner>& corners,
                const std::function<bool(double, double)>& compare) {
  int n = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      bool near_side = false;
      for (size_t k = 0; k < corners.size(); ++k)
        near_side |= SegmentDistance(cx, cy, corners[k], corners[(k + 1) % corners.size()]) < 1.0;
      if (near_side || !compare(cx, cy)) continue;
      for (int c = 0; c < 4; ++c) {
        const size_t i = (static_cast<size_t>(y) * kSize + x) * 4 + c;
        if (std::abs(clipped[i] - reference[i]) > 1) {
          ++n;
          break;
        }
      }
    }
  return n;
}

// Pixels that are not background where `empty(x, y)` holds.
int Drawn(const std::vector<uint8_t>& image, const std::function<bool(double, double)>& empty) {
  int n = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (!empty(x + 0.5, y + 0.5)) continue;
      const size_t i = (static_cast<size_t>(y) * kSize + x) * 4;
      n += image[i] | image[i + 1] | image[i + 2];
    }
  return n;
}

// A quad A B C D whose corner A lies `far` pixels beyond one side of the
// window (dx, dy: the outward direction) and whose diagonals A-C and B-D both
// cross the window; as a polygon, a fifth corner E between D and A.
std::vector<Corner> Kite(int dx, int dy, float far, bool polygon) {
  auto at = [dx, dy](float across, float along) {
    // across: distance from the window centre outwards; along: sideways.
    const float cx = 32 + dx * across + dy * along, cy = 32 + dy * across - dx * along;
    return Corner{cx, cy, 0};
  };
  std::vector<Corner> k = {at(far, 0), at(-8, -32), at(-28, 0), at(-8, 32)};
  if (polygon) k.push_back(at(14, 34));  // outside D-A: convex
  return k;
}

const GLenum kModes[] = {GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

// Left, right, bottom and top: utahgl clips the sides only beyond a guard
// band of 8192 pixels, so A lies beyond it; the reference draws through a
// viewport of 16384 pixels that takes A inside its guard band, unclipped,
// with window coordinates bit for bit the same.
TEST_F(ClipDiagonal, SidePlanes) {
  const int sides[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (GLenum mode : kModes)
    for (const auto& side : sides)
      for (float far : {8300.0f, 12000.0f}) {
        const auto corners = Kite(side[0], side[1], far, mode == GL_POLYGON);
        const auto clipped = Draw(mode, corners, [] { WindowSpace(0, 0, kSize, kSize); });
        const auto reference = Draw(mode, corners, [] { WindowSpace(-8192, -8192, 16384, 16384); });
        EXPECT_EQ(Differences(clipped, reference, corners, [](double, double) { return true; }), 0)
            << "mode 0x" << std::hex << mode << std::dec << " side " << side[0] << "," << side[1]
            << " far " << far;
      }
}

// Near and far: the quad is tilted in z (z = slope * x + offset), so a plane
// z = +-1 cuts it along a vertical line that moves across the window with the
// offset; the reference takes a depth range that holds all of it.
TEST_F(ClipDiagonal, NearAndFarPlanes) {
  constexpr float kSlope = 1.0f / 16;  // z changes by 2 over 32 pixels
  for (GLenum mode : kModes)
    for (float offset : {-3.5f, -2.0f, -1.0f, 1.0f, 2.0f, 3.5f}) {
      auto corners = Kite(-1, 0, 40, mode == GL_POLYGON);
      for (Corner& c : corners) c.z = kSlope * (c.x - 32) + offset;
      const auto z = [&](double x) { return kSlope * (x - 32) + offset; };
      const auto clipped = Draw(mode, corners, [] { WindowSpace(0, 0, kSize, kSize); });
      const auto reference =
          Draw(mode, corners, [] { WindowSpace(0, 0, kSize, kSize, -100, 100); });
      const double margin = kSlope;  // a pixel
      const auto inside = [&](double x, double) { return std::abs(z(x)) < 1 - margin; };
      const auto outside = [&](double x, double) { return std::abs(z(x)) > 1 + margin; };
      EXPECT_EQ(Differences(clipped, reference, corners, inside), 0)
          << "mode 0x" << std::hex << mode << std::dec << " offset " << offset;
      EXPECT_EQ(Drawn(clipped, outside), 0);
    }
}

// A user clip plane x >= p (eye coordinates are window coordinates here)
// moved across the quad; the reference has no clip plane.
TEST_F(ClipDiagonal, UserClipPlane) {
  for (GLenum mode : kModes)
    for (double p : {6.0, 20.0, 33.0, 47.0, 60.0}) {
      const auto corners = Kite(-1, 0, 40, mode == GL_POLYGON);
      const auto clipped = Draw(mode, corners, [p] {
        WindowSpace(0, 0, kSize, kSize);
        const GLdouble plane[4] = {1, 0, 0, -p};
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
      });
      glDisable(GL_CLIP_PLANE0);
      const auto reference = Draw(mode, corners, [] { WindowSpace(0, 0, kSize, kSize); });
      const auto inside = [p](double x, double) { return x > p + 1; };
      const auto outside = [p](double x, double) { return x < p - 1; };
      EXPECT_EQ(Differences(clipped, reference, corners, inside), 0)
          << "mode 0x" << std::hex << mode << std::dec << " plane x >= " << p;
      EXPECT_EQ(Drawn(clipped, outside), 0);
    }
}

}  // namespace
}  // namespace utahgl_test
