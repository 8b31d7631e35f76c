/* egl.glvnd-vendor: a program built against the system's glvnd libEGL and libOpenGL
 * (nothing of utahgl's), run with __EGL_VENDOR_LIBRARY_FILENAMES naming utahgl's vendor
 * JSON. It asks the surfaceless platform and, when `x11` is given, the X11 platform for
 * a pbuffer, clears it and reads a pixel back: the strings must name utahgl, the pixel
 * must be the clear colour, and no EGL or GL error may occur. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

static int check(EGLenum platform, const char *name) {
  EGLDisplay dpy = eglGetPlatformDisplay(platform, EGL_DEFAULT_DISPLAY, NULL);
  EGLint n = 0;
  EGLConfig config;
  const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_NONE};
  const EGLint size[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_NONE};
  if (!eglInitialize(dpy, NULL, NULL) || !eglBindAPI(EGL_OPENGL_API) ||
      !eglChooseConfig(dpy, attribs, &config, 1, &n) || n != 1) {
    printf("%s: no display or configuration (EGL error 0x%x)\n", name, eglGetError());
    return 1;
  }
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
  EGLSurface s = eglCreatePbufferSurface(dpy, config, size);
  if (!ctx || !s || !eglMakeCurrent(dpy, s, s, ctx)) {
    printf("%s: no context or pbuffer (EGL error 0x%x)\n", name, eglGetError());
    return 1;
  }
  unsigned char rgba[4] = {0};
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  const char *egl_vendor = eglQueryString(dpy, EGL_VENDOR);
  const char *gl_vendor = (const char *)glGetString(GL_VENDOR);
  printf("%s: EGL_VENDOR %s, GL_VENDOR %s, GL_VERSION %s, pixel %d %d %d %d\n", name, egl_vendor,
         gl_vendor, (const char *)glGetString(GL_VERSION), rgba[0], rgba[1], rgba[2], rgba[3]);
  const int ok = egl_vendor && strcmp(egl_vendor, "utahgl") == 0 && gl_vendor &&
                 strstr(gl_vendor, "utahgl") && rgba[0] == 51 && rgba[1] == 102 && rgba[2] == 153 &&
                 rgba[3] == 255 && glGetError() == GL_NO_ERROR;
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroySurface(dpy, s);
  eglDestroyContext(dpy, ctx);
  eglTerminate(dpy);
  return ok && eglGetError() == EGL_SUCCESS ? 0 : 1;
}

int main(int argc, char **argv) {
  int failed = check(EGL_PLATFORM_SURFACELESS_MESA, "surfaceless");
  if (argc > 1 && strcmp(argv[1], "x11") == 0) failed |= check(EGL_PLATFORM_X11_KHR, "x11");
  return failed;
}
