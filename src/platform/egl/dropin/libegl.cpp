// <build>/dropin/libEGL.so.1: every EGL function forwards to the EGL face in
// libGL.so.1 (platform/egl/table.h), so that a program linking both libraries
// (xscreensaver's hacks, SDL2) has one pipeline and one current context: the
// GL entry points it calls are libGL.so.1's, and so is the context EGL made
// current.
#include "platform/egl/table.h"

namespace {

const UtahglEglFunctions& face() {
  static const UtahglEglFunctions* const functions = utahgl_egl_functions();
  return *functions;
}

}  // namespace

#define UTAHGL_EGL_FUNCTION(ret, name, params, args) \
  extern "C" __attribute__((visibility("default"))) ret name params { return face().name args; }
#include "platform/egl/functions.inc"
#undef UTAHGL_EGL_FUNCTION
