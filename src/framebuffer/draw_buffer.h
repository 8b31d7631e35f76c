// §4.2.1: what DRAW_BUFFER leaves of colour writes, and §4.3.2: which colour
// buffer READ_BUFFER reads.
#pragma once

#include <GL/gl.h>

#include <array>

#include "framebuffer/framebuffer.h"
#include "state/context.h"

namespace utahgl {

// The colour channels fragments, clears and accumulation returns write:
// none while DRAW_BUFFER is NONE, else the colour writemask's (§4.2.2).
inline std::array<bool, 4> color_write_channels(const Context& ctx) {
  if (ctx.color_buffer.draw_buffer == GL_NONE) return {false, false, false, false};
  return ctx.color_buffer.color_writemask;
}

// Whether table 4.4's `buf` names the back-left buffer, the front-left one.
inline bool names_back(GLenum buf) {
  return buf == GL_BACK || buf == GL_BACK_LEFT || buf == GL_LEFT || buf == GL_FRONT_AND_BACK;
}
inline bool names_front(GLenum buf) { return !(buf == GL_BACK || buf == GL_BACK_LEFT); }

// The colour buffers DRAW_BUFFER writes: `first`, and `second` while it names
// both a front and a separate back buffer (FRONT_AND_BACK, LEFT). Fragments
// go to each after the same tests (§4.1, §4.2.1). NONE keeps `first` (no
// channel is written then).
struct DrawColors {
  ColorBuffer* first = nullptr;
  ColorBuffer* second = nullptr;
};

inline DrawColors draw_colors(const Context& ctx, Framebuffer& fb) {
  const GLenum buf = ctx.color_buffer.draw_buffer;
  if (fb.back.origin == nullptr || buf == GL_NONE) return {&fb.color, nullptr};
  if (!names_front(buf)) return {&fb.back, nullptr};
  return {&fb.color, names_back(buf) ? &fb.back : nullptr};
}

// §4.3.2: ReadPixels, CopyPixels and accumulation read READ_BUFFER's buffer.
inline const ColorBuffer& read_color_buffer(const Context& ctx, const Framebuffer& fb) {
  return fb.back.origin != nullptr && !names_front(ctx.read_buffer) ? fb.back : fb.color;
}

}  // namespace utahgl
