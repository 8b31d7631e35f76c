#include "egl_client.h"

#include <gtest/gtest.h>

namespace egltest {

using glxtest::display;

EGLDisplay x11_display() {
  const EGLDisplay dpy = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, display(), nullptr);
  EXPECT_TRUE(eglInitialize(dpy, nullptr, nullptr));
  EXPECT_TRUE(eglBindAPI(EGL_OPENGL_API));
  return dpy;
}

EGLDisplay surfaceless_display() {
  const EGLDisplay dpy =
      eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EXPECT_TRUE(eglInitialize(dpy, nullptr, nullptr));
  EXPECT_TRUE(eglBindAPI(EGL_OPENGL_API));
  return dpy;
}

EGLConfig choose_config(EGLDisplay dpy, EGLint surface_bit, int depth_bits, int stencil_bits) {
  const EGLint attribs[] = {EGL_SURFACE_TYPE, surface_bit, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_RED_SIZE,     8,           EGL_GREEN_SIZE,      8,
                            EGL_BLUE_SIZE,    8,           EGL_ALPHA_SIZE,      8,
                            EGL_DEPTH_SIZE,   depth_bits,  EGL_STENCIL_SIZE,    stencil_bits,
                            EGL_NONE};
  EGLint n = 0;
  EXPECT_TRUE(eglChooseConfig(dpy, attribs, nullptr, 0, &n));
  std::vector<EGLConfig> configs(static_cast<size_t>(n));
  EXPECT_TRUE(eglChooseConfig(dpy, attribs, configs.data(), n, &n));
  for (EGLConfig c : configs) {
    EGLint depth = -1, stencil = -1;
    eglGetConfigAttrib(dpy, c, EGL_DEPTH_SIZE, &depth);
    eglGetConfigAttrib(dpy, c, EGL_STENCIL_SIZE, &stencil);
    if (depth == depth_bits && stencil == stencil_bits) return c;
  }
  return nullptr;
}

::Window make_window(EGLDisplay dpy, EGLConfig config, int width, int height) {
  Display* x = display();
  EGLint visual_id = 0;
  EXPECT_TRUE(eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_ID, &visual_id));
  XVisualInfo templ{};
  templ.visualid = static_cast<VisualID>(visual_id);
  int n = 0;
  XVisualInfo* vi = XGetVisualInfo(x, VisualIDMask, &templ, &n);
  if (!vi) return None;
  const ::Window root = RootWindow(x, vi->screen);
  XSetWindowAttributes a{};
  a.colormap = XCreateColormap(x, root, vi->visual, AllocNone);
  a.background_pixmap = None;  // the server paints nothing over GL's pixels
  a.border_pixel = 0;
  a.override_redirect = True;
  a.event_mask = StructureNotifyMask | ExposureMask;
  const ::Window w = XCreateWindow(
      x, root, 0, 0, static_cast<unsigned>(width), static_cast<unsigned>(height), 0, vi->depth,
      InputOutput, vi->visual,
      CWColormap | CWBackPixmap | CWBorderPixel | CWOverrideRedirect | CWEventMask, &a);
  XFree(vi);
  XMapWindow(x, w);
  glxtest::wait_mapped(x, w);
  return w;
}

}  // namespace egltest
