// Displays (EGL 1.5 §3.2), their configurations (§3.4) and strings (§3.3),
// errors (§3.1), the client API (§3.7), sync objects (§3.8), images (§3.9)
// and the entry points by name (§3.10).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <X11/Xlib.h>

#include <cstdlib>
#include <cstring>
#include <string_view>
#include <utility>

#include "api/entry.h"
#include "platform/egl/face.h"
#include "platform/egl/table.h"
#include "platform/procs.h"
#include "platform/x11/display.h"

namespace utahgl::egl {
namespace {

constexpr const char* kVendor = "utahgl";
constexpr const char* kVersion = "1.5 utahgl";
constexpr const char* kClientApis = "OpenGL";
constexpr const char* kClientExtensions =
    "EGL_EXT_client_extensions EGL_EXT_platform_base EGL_KHR_client_get_all_proc_addresses "
    "EGL_KHR_platform_x11 EGL_EXT_platform_x11 EGL_MESA_platform_surfaceless";
constexpr const char* kDisplayExtensions =
    "EGL_KHR_create_context EGL_KHR_get_all_proc_addresses EGL_KHR_surfaceless_context";

std::vector<std::unique_ptr<EglDisplay>> g_displays;

EGLenum thread_api() { return thread_state().api; }

// EGL_DEFAULT_DISPLAY on the default platform: X11, or surfaceless when
// EGL_PLATFORM says so (as Mesa reads it).
EGLenum default_platform() {
  const char* p = std::getenv("EGL_PLATFORM");
  return p && std::string_view(p) == "surfaceless" ? EGL_PLATFORM_SURFACELESS_MESA
                                                   : EGL_PLATFORM_X11_KHR;
}

EGLDisplay display_for(EGLenum platform, void* native, int screen) {
  std::lock_guard l(lock());
  for (const auto& d : g_displays)
    if (d->platform == platform && d->native == native && d->screen_asked == screen)
      return succeed(handle(d.get()));
  auto d = std::make_unique<EglDisplay>();
  d->platform = platform;
  d->native = native;
  d->screen_asked = screen;
  g_displays.push_back(std::move(d));
  return succeed(handle(g_displays.back().get()));
}

// §3.2 eglGetPlatformDisplay with its attributes read as EGLAttrib.
template <typename A>
EGLDisplay platform_display(EGLenum platform, void* native, const A* attribs) {
  int screen = -1;
  for (const A* p = attribs; p && p[0] != EGL_NONE; p += 2) {
    if (platform == EGL_PLATFORM_X11_KHR && p[0] == EGL_PLATFORM_X11_SCREEN_KHR)
      screen = static_cast<int>(p[1]);
    else
      return fail(EGL_BAD_ATTRIBUTE, EGL_NO_DISPLAY);
  }
  switch (platform) {
    case EGL_PLATFORM_X11_KHR: return display_for(platform, native, screen);
    case EGL_PLATFORM_SURFACELESS_MESA:
      if (native != nullptr) return fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
      return display_for(platform, nullptr, -1);
    default: return fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
  }
}

bool open_x(EglDisplay& d) {
  if (d.platform != EGL_PLATFORM_X11_KHR) return true;
  d.x = static_cast<Display*>(d.native);
  d.owns_x = d.x == nullptr;
  if (d.owns_x) d.x = XOpenDisplay(nullptr);
  if (!d.x) return false;
  d.screen = d.screen_asked < 0 ? DefaultScreen(d.x) : d.screen_asked;
  if (d.screen >= ScreenCount(d.x)) {
    if (d.owns_x) XCloseDisplay(d.x);
    d.x = nullptr;
    return false;
  }
  return true;
}

template <typename T>
bool write_config_list(const std::vector<T>& list, EGLConfig* configs, EGLint config_size,
                       EGLint* num_config) {
  EGLint n = 0;
  for (const auto& c : list) {
    if (configs && n >= config_size) break;
    if (configs) configs[n] = const_cast<Config*>(&*c);
    ++n;
  }
  *num_config = n;
  return true;
}

// EGL_MATCH_NATIVE_PIXMAP (§3.4.1): the configurations that can render to
// `pixmap`, on its screen with its depth.
bool matches_pixmap(const EglDisplay& d, const Config& c, Pixmap pixmap) {
  ::Window root;
  int x, y;
  unsigned w, h, border, depth = 0;
  Status st = 0;
  if (!x11::quietly(
          d.x, [&] { st = XGetGeometry(d.x, pixmap, &root, &x, &y, &w, &h, &border, &depth); }) ||
      !st)
    return false;
  return (c.surface_type & EGL_PIXMAP_BIT) && RootWindow(d.x, c.fb.screen) == root &&
         static_cast<int>(depth) == c.fb.visual_depth;
}

}  // namespace

EGLenum (*g_current_api)() = thread_api;
EGLenum current_api() { return g_current_api(); }

ThreadState& thread_state() {
  thread_local ThreadState t_state;
  return t_state;
}

std::recursive_mutex& lock() {
  static std::recursive_mutex m;
  return m;
}

bool strict() {
  const char* s = std::getenv("UTAHGL_STRICT");
  return s && std::string_view(s) == "1";
}

EglDisplay* find_display(EGLDisplay dpy) {
  for (const auto& d : g_displays)
    if (handle(d.get()) == dpy) return d.get();
  return nullptr;
}

EglDisplay* initialized_display(EGLDisplay dpy) {
  EglDisplay* d = find_display(dpy);
  if (!d) return fail(EGL_BAD_DISPLAY, nullptr);
  if (!d->initialized) return fail(EGL_NOT_INITIALIZED, nullptr);
  return d;
}

// A range check (addresses as integers: `c` may be any pointer).
const Config* EglDisplay::find_config(EGLConfig c) const {
  const auto at = reinterpret_cast<std::uintptr_t>(c);
  const auto first = reinterpret_cast<std::uintptr_t>(configs.data());
  const auto offset = at - first;
  if (at < first || offset >= configs.size() * sizeof(Config) || offset % sizeof(Config) != 0)
    return nullptr;
  return &configs[offset / sizeof(Config)];
}

std::shared_ptr<EglContext> EglDisplay::find_context(EGLContext c) const {
  for (const auto& p : contexts)
    if (p.get() == c) return p;
  return nullptr;
}

std::shared_ptr<EglSurface> EglDisplay::find_surface(EGLSurface s) const {
  for (const auto& p : surfaces)
    if (p.get() == s) return p;
  return nullptr;
}

EglSync* EglDisplay::find_sync(EGLSync s) const {
  for (const auto& p : syncs)
    if (p.get() == s) return p.get();
  return nullptr;
}

}  // namespace utahgl::egl

using namespace utahgl;
using namespace utahgl::egl;

UTAHGL_EXPORT EGLint eglGetError(void) { return std::exchange(thread_state().error, EGL_SUCCESS); }

// §3.2: a native display of the default platform, X11 (a Display*).
UTAHGL_EXPORT EGLDisplay eglGetDisplay(EGLNativeDisplayType display_id) {
  if (display_id == EGL_DEFAULT_DISPLAY) return display_for(default_platform(), nullptr, -1);
  return display_for(EGL_PLATFORM_X11_KHR, display_id, -1);
}

UTAHGL_EXPORT EGLDisplay eglGetPlatformDisplay(EGLenum platform, void* native_display,
                                               const EGLAttrib* attrib_list) {
  return platform_display(platform, native_display, attrib_list);
}

UTAHGL_EXPORT EGLDisplay eglGetPlatformDisplayEXT(EGLenum platform, void* native_display,
                                                  const EGLint* attrib_list) {
  return platform_display(platform, native_display, attrib_list);
}

// §3.2: initializing an initialized display only reports the version.
UTAHGL_EXPORT EGLBoolean eglInitialize(EGLDisplay dpy, EGLint* major, EGLint* minor) {
  std::lock_guard l(lock());
  EglDisplay* d = find_display(dpy);
  if (!d) return fail(EGL_BAD_DISPLAY, EGL_FALSE);
  if (!d->initialized) {
    if (!open_x(*d)) return fail(EGL_NOT_INITIALIZED, EGL_FALSE);
    if (d->x) {
      const x11::DisplayInfo* info = x11::display_info(d->x);
      const std::vector<x11::FBConfig>* screen = info ? info->configs(d->screen) : nullptr;
      d->configs = make_configs(screen ? *screen : std::vector<x11::FBConfig>{}, true);
    } else {
      d->configs = make_configs(x11::offscreen_configs(1), false);
    }
    d->initialized = true;
  }
  if (major) *major = 1;
  if (minor) *minor = 5;
  return succeed(EGL_TRUE);
}

// §3.2: handles become invalid; what is current stays until released.
UTAHGL_EXPORT EGLBoolean eglTerminate(EGLDisplay dpy) {
  std::lock_guard l(lock());
  EglDisplay* d = find_display(dpy);
  if (!d) return fail(EGL_BAD_DISPLAY, EGL_FALSE);
  if (!d->initialized) return succeed(EGL_TRUE);
  drop_objects(*d);
  d->initialized = false;
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT const char* eglQueryString(EGLDisplay dpy, EGLint name) {
  std::lock_guard l(lock());
  if (dpy == EGL_NO_DISPLAY) {  // EGL_EXT_client_extensions, and §3.3's library version
    if (name == EGL_EXTENSIONS) return succeed(kClientExtensions);
    if (name == EGL_VERSION) return succeed(kVersion);
    return fail(EGL_BAD_DISPLAY, static_cast<const char*>(nullptr));
  }
  if (!initialized_display(dpy)) return nullptr;
  switch (name) {
    case EGL_CLIENT_APIS: return succeed(kClientApis);
    case EGL_EXTENSIONS: return succeed(kDisplayExtensions);
    case EGL_VENDOR: return succeed(kVendor);
    case EGL_VERSION: return succeed(kVersion);
    default: return fail(EGL_BAD_PARAMETER, static_cast<const char*>(nullptr));
  }
}

UTAHGL_EXPORT EGLBoolean eglGetConfigs(EGLDisplay dpy, EGLConfig* configs, EGLint config_size,
                                       EGLint* num_config) {
  std::lock_guard l(lock());
  const EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!num_config) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  std::vector<const Config*> all;
  for (const Config& c : d->configs) all.push_back(&c);
  write_config_list(all, configs, config_size, num_config);
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglChooseConfig(EGLDisplay dpy, const EGLint* attrib_list,
                                         EGLConfig* configs, EGLint config_size,
                                         EGLint* num_config) {
  std::lock_guard l(lock());
  const EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!num_config) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  std::vector<const Config*> chosen;
  EGLint pixmap = 0;
  const EGLint status = choose_configs(d->configs, attrib_list, strict(), chosen, pixmap);
  if (status != EGL_SUCCESS) return fail(status, EGL_FALSE);
  if (pixmap) {
    if (!d->x) return fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE);
    std::erase_if(chosen, [&](const Config* c) {
      return !matches_pixmap(*d, *c, static_cast<Pixmap>(pixmap));
    });
  }
  write_config_list(chosen, configs, config_size, num_config);
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglGetConfigAttrib(EGLDisplay dpy, EGLConfig config, EGLint attribute,
                                            EGLint* value) {
  std::lock_guard l(lock());
  const EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  const Config* c = d->find_config(config);
  if (!c) return fail(EGL_BAD_CONFIG, EGL_FALSE);
  EGLint v = 0;
  if (!egl::attribute(*c, attribute, v)) return fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  if (!value) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  *value = v;
  return succeed(EGL_TRUE);
}

// §3.7: only OpenGL is offered.
UTAHGL_EXPORT EGLBoolean eglBindAPI(EGLenum api) {
  if (api != EGL_OPENGL_API) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  thread_state().api = api;
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLenum eglQueryAPI(void) { return succeed(thread_state().api); }

// §3.8: drawing is complete when a command returns, so a fence is signaled
// as soon as it is made.
UTAHGL_EXPORT EGLSync eglCreateSync(EGLDisplay dpy, EGLenum type, const EGLAttrib* attrib_list) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_NO_SYNC;
  if (type != EGL_SYNC_FENCE) return fail(EGL_BAD_PARAMETER, EGL_NO_SYNC);
  if (attrib_list && attrib_list[0] != EGL_NONE) return fail(EGL_BAD_ATTRIBUTE, EGL_NO_SYNC);
  const ThreadState& t = thread_state();
  if (!t.context || current_api() != EGL_OPENGL_API) return fail(EGL_BAD_MATCH, EGL_NO_SYNC);
  if (t.display != d) return fail(EGL_BAD_MATCH, EGL_NO_SYNC);
  d->syncs.push_back(std::make_unique<EglSync>());
  return succeed(static_cast<EGLSync>(d->syncs.back().get()));
}

UTAHGL_EXPORT EGLBoolean eglDestroySync(EGLDisplay dpy, EGLSync sync) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!d->find_sync(sync)) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  std::erase_if(d->syncs, [&](const auto& s) { return s.get() == sync; });
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLint eglClientWaitSync(EGLDisplay dpy, EGLSync sync, EGLint, EGLTime) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!d->find_sync(sync)) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  return succeed(EGL_CONDITION_SATISFIED);
}

UTAHGL_EXPORT EGLBoolean eglWaitSync(EGLDisplay dpy, EGLSync sync, EGLint flags) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!d->find_sync(sync)) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  if (flags != 0) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  if (!thread_state().context) return fail(EGL_BAD_MATCH, EGL_FALSE);
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglGetSyncAttrib(EGLDisplay dpy, EGLSync sync, EGLint attribute,
                                          EGLAttrib* value) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!d->find_sync(sync)) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  EGLAttrib v = 0;
  switch (attribute) {
    case EGL_SYNC_TYPE: v = EGL_SYNC_FENCE; break;
    case EGL_SYNC_STATUS: v = EGL_SIGNALED; break;
    case EGL_SYNC_CONDITION: v = EGL_SYNC_PRIOR_COMMANDS_COMPLETE; break;
    default: return fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  }
  if (!value) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  *value = v;
  return succeed(EGL_TRUE);
}

// §3.9: the targets are extensions (EGL_KHR_gl_texture_2D_image ...), none
// of which is offered: every target is EGL_BAD_PARAMETER.
UTAHGL_EXPORT EGLImage eglCreateImage(EGLDisplay dpy, EGLContext, EGLenum, EGLClientBuffer,
                                      const EGLAttrib*) {
  std::lock_guard l(lock());
  if (!initialized_display(dpy)) return EGL_NO_IMAGE;
  return fail(EGL_BAD_PARAMETER, EGL_NO_IMAGE);
}

UTAHGL_EXPORT EGLBoolean eglDestroyImage(EGLDisplay dpy, EGLImage) {
  std::lock_guard l(lock());
  if (!initialized_display(dpy)) return EGL_FALSE;
  return fail(EGL_BAD_PARAMETER, EGL_FALSE);
}

// EGL_KHR_get_all_proc_addresses: EGL's functions and GL's, core ones too.
UTAHGL_EXPORT __eglMustCastToProperFunctionPointerType eglGetProcAddress(const char* procname) {
  using Proc = __eglMustCastToProperFunctionPointerType;
  if (!procname) return nullptr;
  const std::string_view n(procname);
  if (Proc p = egl_proc(n)) return p;
  return reinterpret_cast<Proc>(platform::gl_proc(n));
}
