/* egl.atexit: as waffle does for piglit, register an atexit handler first, then dlopen
 * libEGL.so.1 (the drop-in, found by LD_LIBRARY_PATH), make a window surface current
 * and, in the handler (run after the dlopened library's own destructors), destroy it
 * all and close the X display. Nothing may crash or corrupt the heap. */
#include <EGL/egl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

#define EGL_FN(name) static __typeof__(&name) p_##name;
EGL_FN(eglGetDisplay)
EGL_FN(eglInitialize)
EGL_FN(eglBindAPI) EGL_FN(eglChooseConfig) EGL_FN(eglCreateContext) EGL_FN(eglCreateWindowSurface)
    EGL_FN(eglMakeCurrent) EGL_FN(eglDestroySurface) EGL_FN(eglDestroyContext) EGL_FN(eglTerminate)
        EGL_FN(eglSwapBuffers)

            static Display *x;
static EGLDisplay dpy;
static EGLContext ctx;
static EGLSurface surface;

static void teardown(void) {
  p_eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  p_eglDestroySurface(dpy, surface);
  p_eglDestroyContext(dpy, ctx);
  p_eglTerminate(dpy);
  XCloseDisplay(x);
  printf("teardown done\n");
}

int main(void) {
  atexit(teardown);
  void *egl = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (!egl) return 1;
#define LOAD(name) p_##name = (__typeof__(p_##name))dlsym(egl, #name)
  LOAD(eglGetDisplay);
  LOAD(eglInitialize);
  LOAD(eglBindAPI);
  LOAD(eglChooseConfig);
  LOAD(eglCreateContext);
  LOAD(eglCreateWindowSurface);
  LOAD(eglMakeCurrent);
  LOAD(eglDestroySurface);
  LOAD(eglDestroyContext);
  LOAD(eglTerminate);
  LOAD(eglSwapBuffers);
  x = XOpenDisplay(NULL);
  if (!x) return 1;
  dpy = p_eglGetDisplay((EGLNativeDisplayType)x);
  const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_NONE};
  EGLConfig config;
  EGLint n = 0, visual = 0;
  if (!p_eglInitialize(dpy, NULL, NULL) || !p_eglBindAPI(EGL_OPENGL_API) ||
      !p_eglChooseConfig(dpy, attribs, &config, 1, &n) || n != 1)
    return 1;
  XVisualInfo templ, *vi;
  EGL_FN(eglGetConfigAttrib)
  LOAD(eglGetConfigAttrib);
  p_eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_ID, &visual);
  templ.visualid = (VisualID)visual;
  vi = XGetVisualInfo(x, VisualIDMask, &templ, &n);
  if (!vi) return 1;
  XSetWindowAttributes a = {0};
  a.colormap = XCreateColormap(x, DefaultRootWindow(x), vi->visual, AllocNone);
  Window w = XCreateWindow(x, DefaultRootWindow(x), 0, 0, 32, 32, 0, vi->depth, InputOutput,
                           vi->visual, CWColormap, &a);
  XFree(vi);
  ctx = p_eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
  surface = p_eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)w, NULL);
  if (!ctx || !surface || !p_eglMakeCurrent(dpy, surface, surface, ctx)) return 1;
  p_eglSwapBuffers(dpy, surface);
  return 0;
}
