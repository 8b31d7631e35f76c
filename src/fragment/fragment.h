// The per-fragment operations of §4.1 for blocks of 8x8 pixels that
// rasterization hands over with a coverage mask. One specialised function per
// state key does the whole block: nothing is decided per pixel.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "fragment/texture.h"
#include "framebuffer/framebuffer.h"

namespace utahgl::fragment {

// Blocks are kBlockSize pixels square, aligned to multiples of kBlockSize in
// window coordinates, so that 2x2 quads never straddle two blocks.
inline constexpr int kBlockSize = 8;

// An attribute as a plane in window coordinates: a(x, y) = a0 + dadx x + dady y,
// with pixel centres at half-integers (§3.5.1).
struct Plane {
  double a0 = 0.0;
  double dadx = 0.0;
  double dady = 0.0;

  double at(double x, double y) const { return a0 + dadx * x + dady * y; }
};

inline constexpr int kBlockPixels = kBlockSize * kBlockSize;

// Values that come per pixel instead of from planes, each an array of
// kBlockPixels in block order (entry 8j + i is pixel (x + i, y + j) of the
// block at (x, y)); null where the planes apply. Fragments carrying any of
// them must go through the general path (raster::DrawState::shade_general),
// which every state supports; the specialised paths read the planes only.
struct PixelValues {
  // §3.6.4-3.6.5 (DrawPixels, CopyPixels): RGBA in place of the colour
  // planes, clamped to [0, 1] here; the colour sum, fog and everything after
  // still apply.
  const std::array<float, 4>* color = nullptr;
  const float* depth = nullptr;  // window z in [0, 1], in place of the z plane
  // §3.3.2, §3.4.2, §3.11: antialiasing coverage in [0, 1], multiplying alpha
  // after fog and before the alpha test.
  const float* coverage = nullptr;
};

// §3.5.1: depth is interpolated linearly in window space; colours and the fog
// coordinate perspective-correctly, as planes of a / w divided by the plane
// of 1 / w.
struct Attributes {
  Plane z;
  Plane inv_w;
  std::array<Plane, 4> color_over_w;
  std::array<Plane, 3> secondary_over_w;  // §3.9: RGB of the secondary colour; set when summed
  Plane fog_over_w;                       // §3.10: the fog coordinate c; read while fog is on
  // §3.8: s, t, r, q of each unit over w; set for the units GeneralOps::texture names.
  std::array<std::array<Plane, 4>, kMaxTextureUnits> texture_over_w;
  PixelValues pixels;
};

// §4.1.5: the stencil test's constants, read by the stencil paths only.
struct StencilTest {
  uint8_t* buffer = nullptr;  // pixel (0, 0); rows are width indices apart
  GLenum func = GL_ALWAYS;
  uint32_t ref = 0;         // clamped to [0, 2^s - 1]
  uint32_t value_mask = 0;  // masked to the buffer's bits, as are the two below
  uint32_t writemask = 0;
  uint32_t max = 0;  // 2^s - 1
  GLenum sfail = GL_KEEP, dpfail = GL_KEEP, dppass = GL_KEEP;
  // The run-time paths (stencil, general) decide the depth test then: 0 = none.
  GLenum depth_func = 0;
  bool depth_write = false;
};

// The operations only the general path performs, in the order of §3.8-§4.1.
struct GeneralOps {
  const TextureOps* texture = nullptr;  // §3.8: null or no units while texturing is off
  bool color_sum = false;               // §3.9
  bool fog = false;  // §3.10: f from the fog coordinate, C = f C_r + (1 - f) C_f
  GLenum fog_mode = GL_EXP;
  float fog_density = 1.0f, fog_start = 0.0f, fog_end = 1.0f;
  std::array<float, 3> fog_color{};
  bool alpha_test = false;  // §4.1.4: alpha_func of the alpha against alpha_ref (clamped)
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0.0f;
  bool blend = false;  // §4.1.7
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_equation = GL_FUNC_ADD;
  std::array<float, 4> blend_color{};
  bool logic_op = false;  // §4.1.10: overrides blending
  GLenum logic_op_mode = GL_COPY;
  // §4.1.3, for a sample plane of a multisample buffer with MULTISAMPLE on:
  // alpha to coverage keeps the fragments whose alpha exceeds coverage_ref
  // (sample s of n: s / n, as llvmpipe), then alpha to one makes alpha 1.
  bool sample_alpha = false;  // either of the two
  bool alpha_to_coverage = false;
  float coverage_ref = 0.0f;
  bool alpha_to_one = false;
};

// Where fragments land and the state-dependent constants of their path.
struct Target {
  int width = 0;             // pixels per row; four pixels lying inside it are accessed at once
  uint8_t* color = nullptr;  // pixel (0, 0)
  // §4.2.1: a second colour buffer laid out as `color` that fragments also go
  // to (FRONT_AND_BACK); only the general path writes it.
  uint8_t* second_color = nullptr;
  ptrdiff_t color_stride = 0;
  uint32_t color_mask = 0;    // bytes of a pixel word the colour writemask passes (§4.2.2)
  uint32_t* depth = nullptr;  // pixel (0, 0); rows are width values apart
  float depth_scale = 0.0f;   // 2^bits - 1 (§2.11.1)
  uint64_t* samples_passed = nullptr;  // §4.1.6: while an occlusion query is active
  StencilTest stencil;
  GeneralOps ops;
};

// Shades the block whose lower-left pixel is (x, y); bit 8j + i of mask covers
// pixel (x + i, y + j), and only covered pixels are touched.
using BlockFn = void (*)(const Target& target, const Attributes& attributes, int x, int y,
                         uint64_t mask);

// The state a fragment path is specialised on.
struct PathKey {
  bool stencil_test = false;  // enabled and a stencil buffer exists (§4.1.5)
  bool depth_test = false;    // enabled and a depth buffer exists (§4.1.6)
  GLenum depth_func = GL_LESS;
  bool depth_write = false;
  bool color_write = true;  // some channel of the colour writemask is set
  bool color_sum = false;   // §3.9: the secondary colour is added per fragment
  bool general = false;     // texturing, fog, alpha test, blending or logic op: the general path
  ColorFormat format = ColorFormat::kRGBA8;
};

BlockFn select_path(const PathKey& key);

// The general path for a colour format: every operation of Target::ops, the
// stencil and depth tests at run time, and the per-pixel values of Attributes.
BlockFn general_path(ColorFormat format);

}  // namespace utahgl::fragment
