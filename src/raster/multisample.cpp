#include "raster/multisample.h"

#include <algorithm>
#include <cmath>

#include "raster/attributes.h"
#include "raster/coverage.h"
#include "state/context.h"

namespace utahgl::raster {
namespace {

constexpr uint32_t kAllSamples = (1u << kMultisampleSamples) - 1;

// A copy of a DrawState points at its own TextureOps.
void own_texture(DrawState& d) {
  d.target.ops.texture = d.texture.count > 0 ? &d.texture : nullptr;
}

// The geometry moves by (0.5, 0.5) - sample position, in 1/256 pixel (exact:
// the positions are multiples of 1/8).
void move_to_sample(DrawState& d, int sample) {
  const SamplePosition p = kSamplePositions[sample];
  d.subpixel_shift_x += static_cast<int>(std::lround((0.5f - p.x) * kSubpixelOne));
  d.subpixel_shift_y += static_cast<int>(std::lround((0.5f - p.y) * kSubpixelOne));
}

bool finite(const Vertex& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

const MultisampleDraw* prepare_samples(Context& ctx) {
  Framebuffer* fb = ctx.draw_framebuffer;
  if (fb == nullptr || !fb->multisample) return nullptr;
  thread_local MultisampleDraw md;
  md.rules = ctx.multisample.multisample;
  md.mask = coverage_mask(ctx);
  for_each_sample(ctx, kAllSamples, [&] {
    const int s = ctx.draw_framebuffer->sample_index;
    DrawState& d = md.fill[s];
    d = prepare(ctx);  // a plane is single-sample: no recursion
    own_texture(d);
    if (md.rules) move_to_sample(d, s);
    DrawState& p = md.plain[s];
    p = d;
    own_texture(p);
    p.offset_fill = false;
    p.stipple = nullptr;
  });
  return &md;
}

void multisample_triangle(const DrawState& ds, const Vertex& a, const Vertex& b, const Vertex& c) {
  const MultisampleDraw& m = *ds.multisample;
  for (int s = 0; s < kMultisampleSamples; ++s)
    if (m.mask >> s & 1u) triangle(m.fill[s], a, b, c);
}

// §3.5.6: with MULTISAMPLE on, polygons are rasterized by the multisample
// rule whether POLYGON_SMOOTH is on or not.
void multisample_polygon(const DrawState& ds, const Vertex* v, int n, uint32_t boundary_edges,
                         const PolygonOutline* outline) {
  const MultisampleDraw& m = *ds.multisample;
  for (int s = 0; s < kMultisampleSamples; ++s) {
    if (!(m.mask >> s & 1u)) continue;
    if (!m.rules) {
      smooth_polygon(m.fill[s], v, n, boundary_edges, outline);
      continue;
    }
    for (int k = 2; k < n; ++k) triangle(m.fill[s], v[0], v[k - 1], v[k]);
  }
}

// §3.4.4: with MULTISAMPLE on, a line covers the samples of the rectangle of
// the line's width centred on the segment (its length the segment's),
// whether LINE_SMOOTH is on or not; drawn as two triangles that split it
// along a diagonal, which the fill rule shares without a gap or overlap.
// The line stipple is not applied to these rectangles.
void multisample_line(const DrawState& ds, const Vertex& a, const Vertex& b) {
  const MultisampleDraw& m = *ds.multisample;
  if (!m.rules) {
    for (int s = 0; s < kMultisampleSamples; ++s) line(m.fill[s], a, b);
    return;
  }
  if (!finite(a) || !finite(b)) return;
  const double dx = double{b.x} - a.x, dy = double{b.y} - a.y;
  const double length = std::hypot(dx, dy);
  if (!(length > 0.0)) return;
  const double half = 0.5 * ds.smooth_line_width / length;
  const auto moved = [](const Vertex& v, double ox, double oy) {
    Vertex w = v;
    w.x = static_cast<float>(v.x + ox);
    w.y = static_cast<float>(v.y + oy);
    return w;
  };
  const Vertex a0 = moved(a, -dy * half, dx * half), a1 = moved(a, dy * half, -dx * half);
  const Vertex b0 = moved(b, -dy * half, dx * half), b1 = moved(b, dy * half, -dx * half);
  for (int s = 0; s < kMultisampleSamples; ++s) {
    if (!(m.mask >> s & 1u)) continue;
    triangle(m.plain[s], a0, a1, b1);
    triangle(m.plain[s], a0, b1, b0);
  }
}

void multisample_reset_line_stipple(const DrawState& ds) {
  for (const DrawState& d : ds.multisample->fill) reset_line_stipple(d);
}

// §3.3.3: with MULTISAMPLE on, a point covers the samples inside the circle of
// its size centred on it, whether POINT_SMOOTH is on or not.
void multisample_point(const DrawState& ds, const Vertex& a) {
  const MultisampleDraw& m = *ds.multisample;
  if (!m.rules) {
    for (int s = 0; s < kMultisampleSamples; ++s) point(m.fill[s], a);
    return;
  }
  if (!(std::fabs(a.x) <= kMaxCoordinate && std::fabs(a.y) <= kMaxCoordinate)) return;
  if (!(a.point_size > 0.0f)) return;  // also drops NaN
  const double r = 0.5 * std::min(a.point_size, kMaxPointSize);
  const PixelRect& b = ds.bounds;
  const PixelRect box{static_cast<int>(std::clamp<double>(std::floor(a.x - r), b.x0, b.x1)),
                      static_cast<int>(std::clamp<double>(std::floor(a.y - r), b.y0, b.y1)),
                      static_cast<int>(std::clamp<double>(std::floor(a.x + r) + 1.0, b.x0, b.x1)),
                      static_cast<int>(std::clamp<double>(std::floor(a.y + r) + 1.0, b.y0, b.y1))};
  if (box.empty()) return;
  constexpr int kBlock = fragment::kBlockSize;
  for (int s = 0; s < kMultisampleSamples; ++s) {
    if (!(m.mask >> s & 1u)) continue;
    const DrawState& d = m.fill[s];
    const fragment::Attributes attributes = point_attributes(a, d.texture_units);
    const double sx = kSamplePositions[s].x - double{a.x}, sy = kSamplePositions[s].y - double{a.y};
    for (int by = box.y0 & ~(kBlock - 1); by < box.y1; by += kBlock) {
      for (int bx = box.x0 & ~(kBlock - 1); bx < box.x1; bx += kBlock) {
        uint64_t mask = 0;
        for (int j = 0; j < kBlock; ++j) {
          const int y = by + j;
          if (y < box.y0 || y >= box.y1) continue;
          const double ey = y + sy;
          for (int i = 0; i < kBlock; ++i) {
            const int x = bx + i;
            const double ex = x + sx;
            if (x >= box.x0 && x < box.x1 && ex * ex + ey * ey <= r * r)
              mask |= uint64_t{1} << (j * kBlock + i);
          }
        }
        if (mask != 0) d.shade(d.target, attributes, bx, by, mask);
      }
    }
  }
}

}  // namespace utahgl::raster
