// libGLX_utahgl.so.0: utahgl as a vendor of glvnd's libGLX (glvnd/libglxabi.h).
//
// libGLX dlopens "libGLX_<name>.so.0" for a screen (the name from
// __GLX_VENDOR_LIBRARY_NAME, or the one the X server gives), calls __glx_Main
// and from then on:
// - calls utahgl's GLX 1.4 functions (glx.cpp, contexts.cpp) through the
//   pointers getProcAddress gives, after finding the vendor from the screen,
//   context, FBConfig or drawable itself;
// - fills the vendor's GL dispatch table in libGLdispatch from getProcAddress
//   too: utahgl's GL commands find the current context themselves
//   (glXMakeCurrent set it for the thread), so they are handed out as they are;
// - for a GLX extension function it has no slot for, asks each vendor's
//   getDispatchAddress for a dispatch function and tells every vendor its
//   index (setDispatchIndex). The function handed to the program is the first
//   vendor's, so it must find the right vendor for its arguments and call that
//   vendor's implementation (fetchDispatchEntry, which asks that vendor's
//   getProcAddress).
// Only __glx_Main leaves the library (exports-glx-vendor.map): the program's
// glX* and gl* symbols stay libGL's, libGLX's and libOpenGL's.
#include <X11/Xproto.h>  // first: glxproto.h uses its types

#include <GL/glxproto.h>
#include <glvnd/libglxabi.h>

#include <atomic>
#include <string_view>
#include <unordered_map>

#include "platform/glx/display.h"
#include "platform/procs.h"

namespace utahgl::glvnd {
namespace {

const __GLXapiExports* g_exports = nullptr;
__GLXvendorInfo* g_self = nullptr;  // utahgl, as libGLX names it

// The GLX extension functions utahgl implements (functions.inc) that are not in
// libGLX's static GLX 1.4 table, in the order of kDispatch below.
enum Extension : int {
  kCreateContextAttribsARB,
  kSwapIntervalEXT,
  kSwapIntervalMESA,
  kGetSwapIntervalMESA,
  kSwapIntervalSGI,
  kExtensionCount
};
// Each one's index in every vendor's dynamic table, from setDispatchIndex; -1
// until libGLX gives it.
std::atomic<int> g_index[kExtensionCount];

// `vendor`'s implementation of extension `e`, or nullptr.
template <typename F>
F* implementation(__GLXvendorInfo* vendor, Extension e) {
  const int index = g_index[e].load();
  if (!vendor || index < 0) return nullptr;
  return reinterpret_cast<F*>(g_exports->fetchDispatchEntry(vendor, index));
}

// GLX_ARB_create_context: the FBConfig's vendor creates it, libGLX records
// whose it is.
GLXContext create_context_attribs(Display* dpy, GLXFBConfig config, GLXContext share, Bool direct,
                                  const int* attribs) {
  __GLXvendorInfo* vendor = dpy && config ? g_exports->vendorFromFBConfig(dpy, config) : nullptr;
  if (!vendor) return glx::glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreateContextAttribsARB), nullptr;
  auto* create =
      implementation<decltype(glXCreateContextAttribsARB)>(vendor, kCreateContextAttribsARB);
  if (!create) return nullptr;  // a vendor without GLX_ARB_create_context
  GLXContext ctx = create(dpy, config, share, direct, attribs);
  if (ctx && g_exports->addVendorContextMapping(dpy, ctx, vendor) != 0) {
    // Unrecorded, no GLX call could reach it. (Another vendor's context cannot
    // be destroyed from here: its glXDestroyContext has no dispatch index.)
    if (vendor == g_self) glXDestroyContext(dpy, ctx);
    glx::x_error(dpy, BadAlloc, 0, X_GLXCreateContextAttribsARB);
    return nullptr;
  }
  return ctx;
}

// GLX_EXT_swap_control: the drawable's vendor.
void swap_interval_ext(Display* dpy, GLXDrawable drawable, int interval) {
  __GLXvendorInfo* vendor = dpy ? g_exports->vendorFromDrawable(dpy, drawable) : nullptr;
  if (!vendor) return glx::x_error(dpy, BadWindow, drawable, 0);
  auto* swap_interval = implementation<decltype(glXSwapIntervalEXT)>(vendor, kSwapIntervalEXT);
  if (swap_interval) swap_interval(dpy, drawable, interval);
}

// GLX_MESA_swap_control and GLX_SGI_swap_control: the current context's vendor.
int swap_interval_mesa(unsigned int interval) {
  auto* f = implementation<decltype(glXSwapIntervalMESA)>(g_exports->getCurrentDynDispatch(),
                                                          kSwapIntervalMESA);
  return f ? f(interval) : GLX_BAD_CONTEXT;
}

int get_swap_interval_mesa() {
  auto* f = implementation<decltype(glXGetSwapIntervalMESA)>(g_exports->getCurrentDynDispatch(),
                                                             kGetSwapIntervalMESA);
  return f ? f() : 0;
}

int swap_interval_sgi(int interval) {
  auto* f = implementation<decltype(glXSwapIntervalSGI)>(g_exports->getCurrentDynDispatch(),
                                                         kSwapIntervalSGI);
  return f ? f(interval) : GLX_BAD_CONTEXT;
}

struct Dispatch {
  std::string_view name;
  void* function;
};
const Dispatch kDispatch[] = {
    {"glXCreateContextAttribsARB", reinterpret_cast<void*>(&create_context_attribs)},
    {"glXSwapIntervalEXT", reinterpret_cast<void*>(&swap_interval_ext)},
    {"glXSwapIntervalMESA", reinterpret_cast<void*>(&swap_interval_mesa)},
    {"glXGetSwapIntervalMESA", reinterpret_cast<void*>(&get_swap_interval_mesa)},
    {"glXSwapIntervalSGI", reinterpret_cast<void*>(&swap_interval_sgi)},
};
static_assert(sizeof(kDispatch) / sizeof(kDispatch[0]) == kExtensionCount);

// The extension `name` names, or kExtensionCount.
Extension extension_named(const GLubyte* name) {
  const std::string_view n = name ? reinterpret_cast<const char*>(name) : "";
  int e = 0;
  while (e < kExtensionCount && kDispatch[e].name != n) ++e;
  return static_cast<Extension>(e);
}

// A screen utahgl has configurations for (24-bit TrueColor visuals).
Bool is_screen_supported(Display* dpy, int screen) {
  const glx::DisplayInfo* info = glx::display_info(dpy);
  return info && info->configs(screen) && !info->configs(screen)->empty();
}

// utahgl's own GLX functions (for libGLX's static table and fetchDispatchEntry)
// and GL commands (for libGLdispatch).
void* get_proc_address(const GLubyte* name) {
  static const std::unordered_map<std::string_view, void*> glx = {
#define UTAHGL_GLX_FUNCTION(f) {#f, reinterpret_cast<void*>(&f)},
#include "platform/glx/functions.inc"
#undef UTAHGL_GLX_FUNCTION
  };
  const std::string_view n = name ? reinterpret_cast<const char*>(name) : "";
  const auto it = glx.find(n);
  return it != glx.end() ? it->second : reinterpret_cast<void*>(platform::gl_proc(n));
}

void* get_dispatch_address(const GLubyte* name) {
  const Extension e = extension_named(name);
  return e < kExtensionCount ? kDispatch[e].function : nullptr;
}

void set_dispatch_index(const GLubyte* name, int index) {
  const Extension e = extension_named(name);
  if (e < kExtensionCount) g_index[e] = index;
}

}  // namespace
}  // namespace utahgl::glvnd

using namespace utahgl::glvnd;

// The handshake: any 1.x ABI (minor versions only add), the exports kept, the
// required imports given; the optional ones (notifyError, entry-point patching,
// patchThreadAttach) are not used.
extern "C" __attribute__((visibility("default"))) Bool __glx_Main(uint32_t version,
                                                                  const __GLXapiExports* exports,
                                                                  __GLXvendorInfo* vendor,
                                                                  __GLXapiImports* imports) {
  if (GLX_VENDOR_ABI_GET_MAJOR_VERSION(version) != GLX_VENDOR_ABI_MAJOR_VERSION || !exports ||
      !imports)
    return False;
  g_exports = exports;
  g_self = vendor;
  for (std::atomic<int>& index : g_index) index = -1;
  imports->isScreenSupported = is_screen_supported;
  imports->getProcAddress = get_proc_address;
  imports->getDispatchAddress = get_dispatch_address;
  imports->setDispatchIndex = set_dispatch_index;
  imports->notifyError = nullptr;
  imports->isPatchSupported = nullptr;
  imports->initiatePatch = nullptr;
  imports->releasePatch = nullptr;
  imports->patchThreadAttach = nullptr;
  return True;
}
