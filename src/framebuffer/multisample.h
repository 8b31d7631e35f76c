// §3.2.1: the multisample buffer. Each of its SAMPLES planes is a Framebuffer
// of its own (colour, back colour when double-buffered, depth, stencil), so
// rendering a sample is rendering a single-sample framebuffer: the planes take
// every fragment operation as they are, and a draw into a multisampled
// framebuffer goes to each plane in turn (raster/multisample.h). The
// framebuffer's own buffers hold the resolution (the average of the colour
// samples, sample 0's depth and stencil), made on demand before anything reads
// them (presentation, ReadPixels, CopyPixels, CopyTexImage, accumulation).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "framebuffer/framebuffer.h"
#include "state/context.h"

namespace utahgl {

inline constexpr int kMultisampleSamples = 4;

// The standard 4x pattern of llvmpipe (D3D's and Vulkan's standard locations,
// given from the pixel's top-left corner: (0.375, 0.125), (0.875, 0.375),
// (0.125, 0.625), (0.625, 0.875)), in GL window coordinates (y up), where a
// window-system buffer's rows are top-down in llvmpipe: y = 1 - y_top_down.
struct SamplePosition {
  float x, y;  // within the pixel, from its lower-left corner
};
inline constexpr std::array<SamplePosition, kMultisampleSamples> kSamplePositions{
    {{0.375f, 0.875f}, {0.875f, 0.625f}, {0.125f, 0.375f}, {0.625f, 0.125f}}};

struct MultisampleBuffer {
  std::array<Framebuffer, kMultisampleSamples> planes;
  std::vector<uint8_t> front, back;  // the planes' colour storage
  bool resolved = true;              // the framebuffer's buffers hold the planes' resolution
};

// Gives fb (laid out already) sample planes of its size, format and depth and
// stencil bits: colour as fb's buffers hold it, depth and stencil cleared as
// new buffers are; samples 0 removes them. May throw std::bad_alloc.
void allocate_samples(Framebuffer& fb, int samples);

// Makes fb's colour buffers the average of the colour samples and its depth
// and stencil buffers sample 0's; nothing when fb has no planes or is resolved.
void resolve(Framebuffer* fb);

// After fb's colour buffers were written directly (accumulation's RETURN):
// every sample takes its pixel's colour.
void broadcast_color(Framebuffer& fb);

// glXSwapBuffers: the back samples become the front ones too (and the
// framebuffer's back and front their resolution).
void swap_samples(Framebuffer& fb);

// §4.1.3: the samples SAMPLE_COVERAGE lets fragments reach (bit s for sample
// s), all of them unless MULTISAMPLE and SAMPLE_COVERAGE are on.
uint32_t coverage_mask(const Context& ctx);

// Runs `draw` once for each plane of ctx's draw framebuffer that `mask`
// names, with the plane as the draw framebuffer; false (running nothing) when
// the framebuffer has no planes.
template <typename F>
bool for_each_sample(Context& ctx, uint32_t mask, F&& draw) {
  Framebuffer* const fb = ctx.draw_framebuffer;
  if (fb == nullptr || !fb->multisample) return false;
  struct Restore {
    Context& ctx;
    Framebuffer* fb;
    ~Restore() { ctx.draw_framebuffer = fb; }
  } restore{ctx, fb};
  fb->multisample->resolved = false;
  for (int s = 0; s < kMultisampleSamples; ++s) {
    if (!(mask >> s & 1u)) continue;
    ctx.draw_framebuffer = &fb->multisample->planes[s];
    draw();
  }
  return true;
}

}  // namespace utahgl
