#include "platform/glx/display.h"

#include <X11/Xlibint.h>

namespace utahgl::glx {
namespace {

void report(Display* dpy, int code, int request, XID resource, int minor_opcode) {
  XErrorEvent e{};
  e.type = X_Error;
  e.display = dpy;
  e.resourceid = resource;
  e.serial = NextRequest(dpy) - 1;
  e.error_code = static_cast<unsigned char>(code);
  e.request_code = static_cast<unsigned char>(request);
  e.minor_code = static_cast<unsigned char>(minor_opcode);
  XErrorHandler handler = XSetErrorHandler(nullptr);  // reads the installed one
  XSetErrorHandler(handler);
  if (handler) handler(dpy, &e);
}

}  // namespace

void glx_error(Display* dpy, int glx_code, XID resource, int minor_opcode) {
  const DisplayInfo* d = display_info(dpy);
  if (d) report(dpy, d->error_base + glx_code, d->glx_opcode, resource, minor_opcode);
}

void x_error(Display* dpy, int core, XID resource, int minor_opcode) {
  const DisplayInfo* d = display_info(dpy);
  if (d) report(dpy, core, d->glx_opcode, resource, minor_opcode);
}

}  // namespace utahgl::glx
