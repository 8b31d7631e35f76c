// The EGL 1.5 face: displays (§3.2), contexts (§3.7) and surfaces (§3.5) over
// the presentation path GLX uses (platform/x11), on the X11 platform
// (EGL_KHR_platform_x11, EGL_EXT_platform_x11, the default display) and on the
// surfaceless one (EGL_MESA_platform_surfaceless: pbuffers, no X server).
//
// Handles are the addresses of the records below, looked up in the lists of
// their display before use, so a foreign or stale handle is an EGL error,
// never a dereference. A display's record lives as long as the process (the
// same native display always gives the same EGLDisplay, §3.2); contexts and
// surfaces are held by shared_ptr, so one destroyed, or its display
// terminated, while current stays until released (§3.2, §3.7.2).
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <memory>
#include <mutex>
#include <vector>

#include "platform/egl/configs.h"
#include "platform/x11/surface.h"
#include "state/context.h"

namespace utahgl::egl {

struct EglContext;

struct EglSurface {
  std::shared_ptr<x11::Surface> s;
  const Config* config = nullptr;
  EGLint type = EGL_WINDOW_BIT;  // EGL_WINDOW_BIT, EGL_PIXMAP_BIT or EGL_PBUFFER_BIT
  EGLint swap_behavior = EGL_BUFFER_DESTROYED;
  EglContext* bound = nullptr;  // the context it is current with, if any
};

struct EglDisplay;

struct EglContext {
  utahgl::Context gl;
  EglDisplay* display = nullptr;
  const Config* config = nullptr;
  std::shared_ptr<EglSurface> draw, read;
  bool current = false;  // to some thread
};

struct EglSync {
  EGLenum type = EGL_SYNC_FENCE;
};

struct EglDisplay {
  EGLenum platform = EGL_PLATFORM_X11_KHR;  // or EGL_PLATFORM_SURFACELESS_MESA
  void* native = nullptr;                   // as given: EGL_DEFAULT_DISPLAY or a Display*
  int screen_asked = -1;                    // EGL_PLATFORM_X11_SCREEN_KHR; -1: the default
  int screen = 0;                           // the one used while initialized
  Display* x = nullptr;                     // the connection used while initialized
  bool owns_x = false;                      // opened by eglInitialize (the default display)
  bool initialized = false;
  std::vector<Config> configs;
  std::vector<std::shared_ptr<EglContext>> contexts;
  std::vector<std::shared_ptr<EglSurface>> surfaces;
  std::vector<std::unique_ptr<EglSync>> syncs;

  const Config* find_config(EGLConfig c) const;
  std::shared_ptr<EglContext> find_context(EGLContext c) const;
  std::shared_ptr<EglSurface> find_surface(EGLSurface s) const;
  EglSync* find_sync(EGLSync s) const;
};

// The calling thread's EGL state (§3.1, §3.7.3).
struct ThreadState {
  EGLint error = EGL_SUCCESS;
  EGLenum api = EGL_NONE;  // OpenGL ES is not offered, so EGL_NONE until eglBindAPI
  std::shared_ptr<EglContext> context;
  EglDisplay* display = nullptr;
};
ThreadState& thread_state();

// The bound API: the thread's own, or glvnd's libEGL's (which keeps it) in the vendor library.
extern EGLenum (*g_current_api)();
EGLenum current_api();

// One lock for every record; held by each entry point while it runs.
std::recursive_mutex& lock();

// Records `error` for eglGetError and returns `result`: `return fail(EGL_BAD_DISPLAY, EGL_FALSE)`.
template <typename T>
T fail(EGLint error, T result) {
  thread_state().error = error;
  return result;
}
// Success: EGL_SUCCESS for eglGetError.
template <typename T>
T succeed(T result) {
  thread_state().error = EGL_SUCCESS;
  return result;
}

// The display `dpy` names, or nullptr.
EglDisplay* find_display(EGLDisplay dpy);
inline EGLDisplay handle(EglDisplay* d) { return static_cast<EGLDisplay>(d); }
// An initialized display, else the error (EGL_BAD_DISPLAY, EGL_NOT_INITIALIZED) recorded.
EglDisplay* initialized_display(EGLDisplay dpy);

// Releases the thread's current context (after the implicit flush).
void release_current();
// What terminate leaves of a display's objects: those current to a thread.
void drop_objects(EglDisplay& d);

// UTAHGL_STRICT=1: the spec's error where Mesa is lenient.
bool strict();

}  // namespace utahgl::egl
