#include "platform/egl/table.h"

#include <unordered_map>

const UtahglEglFunctions* utahgl_egl_functions(void) {
  static const UtahglEglFunctions table = {
#define UTAHGL_EGL_FUNCTION(ret, name, params, args) &::name,
#include "platform/egl/functions.inc"
#undef UTAHGL_EGL_FUNCTION
  };
  return &table;
}

namespace utahgl::egl {

__eglMustCastToProperFunctionPointerType egl_proc(std::string_view name) {
  using Proc = __eglMustCastToProperFunctionPointerType;
  static const std::unordered_map<std::string_view, Proc> table = {
#define UTAHGL_EGL_FUNCTION(ret, name, params, args) {#name, reinterpret_cast<Proc>(&::name)},
#include "platform/egl/functions.inc"
#undef UTAHGL_EGL_FUNCTION
  };
  const auto it = table.find(name);
  return it == table.end() ? nullptr : it->second;
}

}  // namespace utahgl::egl
