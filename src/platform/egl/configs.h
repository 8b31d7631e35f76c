// EGL's view of the configurations (platform/x11/configs.h): EGL 1.5 table
// 3.1's attributes and eglChooseConfig's matching and sort (§3.4, §3.4.1,
// table 3.4). EGL has no accumulation buffers, so configurations with one are
// not offered; double-buffered ones serve windows and pbuffers (a window
// surface renders to its back buffer, EGL_RENDER_BUFFER), single-buffered
// ones pixmaps and pbuffers.
#pragma once

#include <EGL/egl.h>

#include <vector>

#include "platform/x11/configs.h"

namespace utahgl::egl {

struct Config {
  x11::FBConfig fb;
  EGLint surface_type = 0;  // EGL_WINDOW_BIT | EGL_PIXMAP_BIT | EGL_PBUFFER_BIT ...
};

constexpr EGLint kMaxSwapInterval = 1000;

// The EGL configurations of a list of the presentation path's: `windows` says
// whether the display has X windows and pixmaps (false: pbuffers only).
std::vector<Config> make_configs(const std::vector<x11::FBConfig>& all, bool windows);

// Table 3.1's value of `attribute`; false for attributes EGL does not define.
bool attribute(const Config& c, EGLint attribute, EGLint& value);

// eglChooseConfig (§3.4.1): those matching `attribs`, best first. Returns
// EGL_SUCCESS, or EGL_BAD_ATTRIBUTE for an attribute (or value) EGL does not
// define. `native_pixmap` receives EGL_MATCH_NATIVE_PIXMAP's value (0 if none):
// the face checks it, the configurations knowing nothing of X pixmaps.
// `strict`: EGL_RENDERABLE_TYPE's and EGL_CONFORMANT's bits of other APIs than
// OpenGL (and the default EGL_OPENGL_ES_BIT) must match; by default only the
// OpenGL bit counts, as every configuration Mesa offers has the ES bits.
EGLint choose_configs(const std::vector<Config>& all, const EGLint* attribs, bool strict,
                      std::vector<const Config*>& out, EGLint& native_pixmap);

}  // namespace utahgl::egl
