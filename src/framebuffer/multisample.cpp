#include "framebuffer/multisample.h"

#include <algorithm>
#include <cstring>

#include "framebuffer/pixel_format.h"

namespace utahgl {
namespace {

size_t pixel_count(const Framebuffer& fb) {
  return static_cast<size_t>(fb.width) * static_cast<size_t>(fb.height);
}

// A plane's colour buffer in `storage` (bottom row first), laid out as `like`.
ColorBuffer plane_color(std::vector<uint8_t>& storage, size_t offset, int width,
                        const ColorBuffer& like) {
  ColorBuffer c;
  c.format = like.format;
  c.origin = storage.data() + offset;
  c.row_stride = static_cast<ptrdiff_t>(width) * layout(like.format).bytes;
  return c;
}

// The rows of `to` become those of `from` (same size and format).
void copy_color(const ColorBuffer& from, const ColorBuffer& to, int width, int height) {
  const size_t row = static_cast<size_t>(width) * layout(from.format).bytes;
  for (int y = 0; y < height; ++y)
    std::memcpy(to.origin + y * to.row_stride, from.origin + y * from.row_stride, row);
}

// Each byte the rounded average of the samples' bytes.
void average(const std::array<const ColorBuffer*, kMultisampleSamples>& from, const ColorBuffer& to,
             int width, int height) {
  const size_t row = static_cast<size_t>(width) * layout(to.format).bytes;
  for (int y = 0; y < height; ++y) {
    const uint8_t* p[kMultisampleSamples];
    for (int s = 0; s < kMultisampleSamples; ++s) p[s] = from[s]->origin + y * from[s]->row_stride;
    uint8_t* out = to.origin + y * to.row_stride;
    for (size_t i = 0; i < row; ++i) {
      const unsigned sum = unsigned{p[0][i]} + p[1][i] + p[2][i] + p[3][i];
      out[i] = static_cast<uint8_t>((sum + kMultisampleSamples / 2) / kMultisampleSamples);
    }
  }
}

}  // namespace

void allocate_samples(Framebuffer& fb, int samples) {
  fb.multisample.reset();
  fb.samples = 0;
  if (samples <= 0 || fb.width <= 0 || fb.height <= 0 || fb.color.origin == nullptr) return;
  auto ms = std::make_shared<MultisampleBuffer>();
  const size_t plane_bytes = pixel_count(fb) * static_cast<size_t>(layout(fb.color.format).bytes);
  ms->front.assign(plane_bytes * kMultisampleSamples, 0);
  if (fb.back.origin != nullptr) ms->back.assign(plane_bytes * kMultisampleSamples, 0);
  for (int s = 0; s < kMultisampleSamples; ++s) {
    Framebuffer& p = ms->planes[s];
    p.width = fb.width;
    p.height = fb.height;
    p.sample_index = s;
    p.color = plane_color(ms->front, plane_bytes * s, fb.width, fb.color);
    if (fb.back.origin != nullptr)
      p.back = plane_color(ms->back, plane_bytes * s, fb.width, fb.back);
    p.depth.bits = fb.depth.bits;
    if (p.has_depth()) p.depth.data.assign(pixel_count(fb), p.depth.max_value());
    p.stencil.bits = fb.stencil.bits;
    if (p.has_stencil()) p.stencil.data.assign(pixel_count(fb), 0);
  }
  fb.multisample = std::move(ms);
  fb.samples = kMultisampleSamples;
  broadcast_color(fb);  // the samples start as the buffers' pixels
}

void resolve(Framebuffer* fb) {
  if (fb == nullptr || !fb->multisample || fb->multisample->resolved) return;
  MultisampleBuffer& ms = *fb->multisample;
  std::array<const ColorBuffer*, kMultisampleSamples> front, back;
  for (int s = 0; s < kMultisampleSamples; ++s) {
    front[s] = &ms.planes[s].color;
    back[s] = &ms.planes[s].back;
  }
  average(front, fb->color, fb->width, fb->height);
  if (fb->back.origin != nullptr && !ms.back.empty())
    average(back, fb->back, fb->width, fb->height);
  // §4.3.2: depth and stencil reads may take any function of the samples: sample 0's.
  const Framebuffer& first = ms.planes[0];
  if (fb->depth.data.size() == first.depth.data.size()) fb->depth.data = first.depth.data;
  if (fb->stencil.data.size() == first.stencil.data.size()) fb->stencil.data = first.stencil.data;
  ms.resolved = true;
}

void broadcast_color(Framebuffer& fb) {
  if (!fb.multisample) return;
  for (Framebuffer& p : fb.multisample->planes) {
    copy_color(fb.color, p.color, fb.width, fb.height);
    if (fb.back.origin != nullptr && p.back.origin != nullptr)
      copy_color(fb.back, p.back, fb.width, fb.height);
  }
  fb.multisample->resolved = false;  // the depth and stencil resolution may be older
}

void swap_samples(Framebuffer& fb) {
  if (!fb.multisample || fb.back.origin == nullptr) return;
  resolve(&fb);
  MultisampleBuffer& ms = *fb.multisample;
  if (ms.back.size() == ms.front.size())
    std::copy(ms.back.begin(), ms.back.end(), ms.front.begin());
}

uint32_t coverage_mask(const Context& ctx) {
  constexpr uint32_t kAll = (1u << kMultisampleSamples) - 1;
  const MultisampleState& m = ctx.multisample;
  if (!m.multisample || !m.sample_coverage) return kAll;
  // As Mesa: the first floor(value × SAMPLES) samples, inverted when asked.
  const int n = static_cast<int>(m.sample_coverage_value * kMultisampleSamples);
  const uint32_t bits = (1u << std::clamp(n, 0, kMultisampleSamples)) - 1;
  return m.sample_coverage_invert ? bits ^ kAll : bits;
}

}  // namespace utahgl
