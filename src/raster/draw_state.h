// The snapshot of the context that rasterization works from during one draw
// call: where pixels may go and which fragment path shades them.
#pragma once

#include "fragment/fragment.h"
#include "raster/raster.h"

namespace utahgl::raster {

// A half-open rectangle of pixels, [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// §3.4.2: the line stipple, and its counter s of fragments produced so far.
struct LineStipple {
  bool enabled = false;
  uint16_t pattern = 0xffff;
  int factor = 1;
  mutable int64_t counter = 0;
};

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1,
          a.y1 < b.y1 ? a.y1 : b.y1};
}

struct MultisampleDraw;  // raster/multisample.h

struct DrawState {
  fragment::Target target;
  fragment::BlockFn shade = nullptr;  // never called while bounds is empty
  // The general path for this state: blocks whose Attributes carry per-pixel
  // values (fragment::PixelValues) must be shaded by it instead of `shade`.
  fragment::BlockFn shade_general = nullptr;
  PixelRect bounds;  // viewport ∩ framebuffer ∩ scissor (§4.1.2): primitives draw nothing outside
  // framebuffer ∩ scissor: what bounds fragments the viewport does not
  // (bitmaps, DrawPixels, CopyPixels: §4.1.1)
  PixelRect window_bounds;
  int framebuffer_height = 0;  // lines mirror into llvmpipe's top-down frame
  bool color_sum = false;      // §3.9: the secondary colour is interpolated and added
  int line_width = 1;          // §3.4.2: rounded and clamped to the supported range
  // §3.3, §3.4.2: antialiasing; smooth widths are clamped, not rounded.
  bool point_smooth = false, line_smooth = false;
  float smooth_line_width = 1.0f;
  LineStipple line_stipple;
  int subpixel_shift_x = 0;  // test hook, in 1/256 pixel (Context)
  int subpixel_shift_y = 0;
  // §3.5.5: polygon offset, the units already multiplied by r; which modes take it.
  float offset_factor = 0.0f;
  float offset_units = 0.0f;
  bool offset_point = false, offset_line = false, offset_fill = false;
  // §3.5.6: the polygon stipple rows while POLYGON_STIPPLE is enabled, else null.
  const uint32_t* stipple = nullptr;
  // §3.8: the units that texture this draw (target.ops.texture points here
  // while there are any) and, bit u for unit u, whose planes primitives set.
  fragment::TextureOps texture;
  uint32_t texture_units = 0;
  // §3.2.1: a multisampled framebuffer's draw, each sample plane's state;
  // primitives go there instead (one branch per primitive), null otherwise.
  const MultisampleDraw* multisample = nullptr;
};

}  // namespace utahgl::raster
