// §3.2.1: primitives into a multisampled framebuffer. Each sample plane
// (framebuffer/multisample.h) is drawn as a single-sample framebuffer: with
// MULTISAMPLE on, its state moves the geometry by the centre's offset from its
// sample position, so the single-sample coverage rules at pixel centres
// become coverage at that sample (and the colour, texture coordinates and
// depth are evaluated there); points and lines take the multisample shapes of
// §3.3.3 and §3.4.4 and POLYGON_SMOOTH gives way to §3.5.6. With MULTISAMPLE
// off each plane gets the single-sample fragments of the pixel centres (§3.2.1:
// the fragment's colour, depth and stencil go to every sample).
#pragma once

#include <array>
#include <cstdint>

#include "framebuffer/multisample.h"
#include "raster/draw_state.h"
#include "raster/raster.h"

namespace utahgl::raster {

struct MultisampleDraw {
  std::array<DrawState, kMultisampleSamples> fill;  // each plane's state
  // The same without polygon offset or stipple: lines drawn as rectangles.
  std::array<DrawState, kMultisampleSamples> plain;
  uint32_t mask = 0;   // §4.1.3: the samples fragments reach
  bool rules = false;  // MULTISAMPLE on: the multisample rasterization rules
};

// The planes' states for a draw into ctx's draw framebuffer, null when it is
// single-sample. Valid until the next call on the same thread.
const MultisampleDraw* prepare_samples(Context& ctx);

// The primitives of raster.h, given ds.multisample.
void multisample_triangle(const DrawState& ds, const Vertex& a, const Vertex& b, const Vertex& c);
void multisample_polygon(const DrawState& ds, const Vertex* v, int n, uint32_t boundary_edges,
                         const PolygonOutline* outline);
void multisample_line(const DrawState& ds, const Vertex& a, const Vertex& b);
void multisample_reset_line_stipple(const DrawState& ds);
void multisample_point(const DrawState& ds, const Vertex& a);

}  // namespace utahgl::raster
