// The EGL face's functions as one table (functions.inc): libGL.so.1 exports
// it, so that the drop-in libEGL.so.1 forwards every call into the one
// pipeline and the one current context of libGL.so.1; the glvnd vendor and
// eglGetProcAddress read it by name.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string_view>

struct UtahglEglFunctions {
#define UTAHGL_EGL_FUNCTION(ret, name, params, args) ret(*name) params;
#include "platform/egl/functions.inc"
#undef UTAHGL_EGL_FUNCTION
};

extern "C" __attribute__((visibility("default"))) const UtahglEglFunctions* utahgl_egl_functions(
    void);

namespace utahgl::egl {

// The EGL function `name`, or nullptr.
__eglMustCastToProperFunctionPointerType egl_proc(std::string_view name);

}  // namespace utahgl::egl
