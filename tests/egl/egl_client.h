// What the EGL client tests share beside glxtest's helpers (tests/glx/client.h):
// the X11 display through EGL, configurations with exact buffer sizes, and
// windows of a configuration's visual.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "../glx/client.h"

namespace egltest {

// The test's X connection as an EGL display of the X11 platform, initialized,
// with OpenGL bound.
EGLDisplay x11_display();
// The surfaceless platform's display, initialized, with OpenGL bound.
EGLDisplay surfaceless_display();

// The configuration with `surface_bit` and exactly these depth and stencil
// sizes and 8-bit RGBA, as the OSMesa reference has; nullptr when none.
EGLConfig choose_config(EGLDisplay dpy, EGLint surface_bit, int depth_bits, int stencil_bits);

// A mapped window of the configuration's native visual.
::Window make_window(EGLDisplay dpy, EGLConfig config, int width, int height);

}  // namespace egltest
