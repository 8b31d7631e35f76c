// The framebuffer configurations utahgl offers on X (GLX 1.4 §3.3.3, EGL 1.5
// §3.4), one list for both faces: RGBA8 on every 24-bit TrueColor visual with
// 8-bit channels, single or double buffered, with a 24-bit depth and 8-bit
// stencil buffer, depth only, or neither, each with or without an
// accumulation buffer; those without one again with a 4-sample multisample
// buffer (GLX_ARB_multisample, EGL_SAMPLES); and all of them again without
// alpha (RGB8) on the visuals laid out as BGRA. Each face reads them through its own attribute
// table (glx/configs.h, egl/configs.h).
#pragma once

#include <X11/Xlib.h>

#include <vector>

#include "framebuffer/framebuffer.h"

namespace utahgl::x11 {

struct FBConfig {
  int id = 0;  // unique on the display (GLX_FBCONFIG_ID, EGL_CONFIG_ID)
  int screen = 0;
  Visual* visual = nullptr;  // nullptr: offscreen only (no X visual)
  VisualID visual_id = 0;
  int visual_depth = 24;
  ColorFormat format = ColorFormat::kBGRA8;  // the XImage's byte order
  int alpha_size = 8;                        // 0: no alpha bitplanes (RGB8)
  bool double_buffer = false;
  int depth_size = 0;
  int stencil_size = 0;
  int accum_size = 0;  // per component
  int samples = 0;     // §3.2.1's multisample buffer: 0, or kMultisampleSamples

  // The colour buffers' layout: the XImage's, its fourth byte unused without alpha.
  ColorFormat buffer_format() const;
};

constexpr int kChannelBits = 8;
constexpr int kAccumBits = 16;  // framebuffer/AccumBuffer's signed 16 bits per channel

// The configurations of `screen`, best first as glXGetFBConfigs lists them.
std::vector<FBConfig> make_configs(Display* dpy, int screen, int first_id);

// The same kinds of buffers with no X visual, laid out as BGRA (and BGRX
// without alpha): for rendering with no X server (EGL's surfaceless platform).
std::vector<FBConfig> offscreen_configs(int first_id);

// The channel layout of a visual, when utahgl can render into it.
bool visual_format(Display* dpy, const Visual* visual, int depth, ColorFormat& out);

}  // namespace utahgl::x11
