// libEGL_utahgl.so.0: the EGL face as a glvnd vendor (glvnd/libeglabi.h).
// glvnd's libEGL keeps the bound API, the current context's record and the
// client extensions of EGL_EXT_platform_base; it finds utahgl's EGL and GL
// functions by name and calls them, so this library exports only __egl_Main.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <glvnd/libeglabi.h>

#include <string_view>

#include "platform/egl/face.h"
#include "platform/egl/table.h"
#include "platform/procs.h"

namespace utahgl::egl {
namespace {

constexpr const char* kPlatformExtensions =
    "EGL_KHR_platform_x11 EGL_EXT_platform_x11 EGL_MESA_platform_surfaceless";
// What libEGL adds to its own client extensions (the platforms come from
// getVendorString).
constexpr const char* kClientExtensions = "EGL_KHR_client_get_all_proc_addresses";

const __EGLapiExports* g_exports = nullptr;

EGLenum glvnd_api() { return g_exports->getCurrentApi(); }

// EGL_NONE: eglGetDisplay(EGL_DEFAULT_DISPLAY), on the default platform.
EGLDisplay get_platform_display(EGLenum platform, void* native, const EGLAttrib* attribs) {
  if (platform == EGL_NONE)
    return native == nullptr ? eglGetDisplay(EGL_DEFAULT_DISPLAY) : EGL_NO_DISPLAY;
  return eglGetPlatformDisplay(platform, native, attribs);
}

EGLBoolean supports_api(EGLenum api) { return api == EGL_OPENGL_API ? EGL_TRUE : EGL_FALSE; }

const char* vendor_string(int name) {
  return name == __EGL_VENDOR_STRING_PLATFORM_EXTENSIONS ? kPlatformExtensions : nullptr;
}

const char* EGLAPIENTRY query_string(EGLDisplay dpy, EGLint name) {
  if (dpy == EGL_NO_DISPLAY && name == EGL_EXTENSIONS) return kClientExtensions;
  return eglQueryString(dpy, name);
}

void* get_proc_address(const char* name) {
  if (!name) return nullptr;
  const std::string_view n(name);
  if (n == "eglQueryString") return reinterpret_cast<void*>(&query_string);
  if (auto p = egl_proc(n)) return reinterpret_cast<void*>(p);
  return reinterpret_cast<void*>(platform::gl_proc(n));
}

// utahgl has no EGL display extension functions for libEGL to dispatch.
void* get_dispatch_address(const char*) { return nullptr; }
void set_dispatch_index(const char*, int) {}

}  // namespace
}  // namespace utahgl::egl

extern "C" __attribute__((visibility("default"))) EGLBoolean __egl_Main(
    uint32_t version, const __EGLapiExports* exports, __EGLvendorInfo*, __EGLapiImports* imports) {
  using namespace utahgl::egl;
  if (EGL_VENDOR_ABI_GET_MAJOR_VERSION(version) != EGL_VENDOR_ABI_MAJOR_VERSION || !exports ||
      !imports)
    return EGL_FALSE;
  g_exports = exports;
  g_current_api = glvnd_api;
  imports->getPlatformDisplay = get_platform_display;
  imports->getSupportsAPI = supports_api;
  imports->getVendorString = vendor_string;
  imports->getProcAddress = get_proc_address;
  imports->getDispatchAddress = get_dispatch_address;
  imports->setDispatchIndex = set_dispatch_index;
  return EGL_TRUE;
}
