// GLX's errors, reported to the client's X error handler as the server would
// (GLX 1.4 §3.3.1 and the GLX protocol's error codes), and the X connection's
// record (platform/x11/display.h) under GLX's namespace.
#pragma once

#include <X11/Xlib.h>

#include "platform/x11/display.h"

namespace utahgl::glx {

using x11::begin_quiet;
using x11::display_info;
using x11::DisplayInfo;
using x11::end_quiet;
using x11::quietly;

// `glx_code` is GLX's error number (GLXBadContext...), `core` a core X one.
void glx_error(Display* dpy, int glx_code, XID resource, int minor_opcode);
void x_error(Display* dpy, int core, XID resource, int minor_opcode);

}  // namespace utahgl::glx
