// The framebuffer configurations utahgl's GLX offers (GLX 1.4 §3.3.3): RGBA8
// on every 24-bit TrueColor visual with 8-bit channels, single or double
// buffered, with a 24-bit depth and 8-bit stencil buffer, depth only, or
// neither, each with or without an accumulation buffer; those without one
// again with a 4-sample multisample buffer (GLX_ARB_multisample); and all of
// them again without alpha (RGB8) on the visuals laid out as BGRA.
#pragma once

#include <X11/Xlib.h>

#include <vector>

#include "framebuffer/framebuffer.h"

namespace utahgl::glx {

struct FBConfig {
  int id = 0;  // GLX_FBCONFIG_ID, unique on the display
  int screen = 0;
  Visual* visual = nullptr;
  VisualID visual_id = 0;
  int visual_depth = 24;
  ColorFormat format = ColorFormat::kBGRA8;  // the XImage's byte order
  int alpha_size = 8;                        // 0: no alpha bitplanes (RGB8)
  bool double_buffer = false;
  int depth_size = 0;
  int stencil_size = 0;
  int accum_size = 0;  // per component
  int samples = 0;  // GLX_SAMPLES (GLX_SAMPLE_BUFFERS is 1 when > 0): §3.2.1's multisample buffer

  // Table 3.1's value of `attribute`; false for attributes GLX does not define.
  bool attribute(int attribute, int& value) const;
  // The colour buffers' layout: the XImage's, its fourth byte unused without alpha.
  ColorFormat buffer_format() const;
};

// The configurations of `screen`, best first as glXGetFBConfigs lists them.
std::vector<FBConfig> make_configs(Display* dpy, int screen, int first_id);

// glXChooseFBConfig (§3.3.3): those matching the GLX 1.3 attribute list,
// sorted by table 3.4's rules; false for an attribute GLX does not define.
bool choose_configs(const std::vector<FBConfig>& all, const int* attribs,
                    std::vector<const FBConfig*>& out);

// glXChooseVisual (§3.4): the best for a GLX 1.2 list, nullptr when none matches.
const FBConfig* choose_visual_config(const std::vector<FBConfig>& all, const int* attribs);

// The channel layout of a visual, when utahgl can render into it.
bool visual_format(Display* dpy, const Visual* visual, int depth, ColorFormat& out);

}  // namespace utahgl::glx
