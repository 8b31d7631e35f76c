// The EGL face on the X11 platform: what eglinfo shows, window and pixmap
// surfaces and their errors (EGL 1.5 §3.5), the default display, and one set
// of GL entry points shared by the drop-in libEGL.so.1 and libGL.so.1.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "egl_client.h"

namespace egltest {
namespace {

using glxtest::display;

bool has_word(const char* list, const char* word) {
  const std::string s = std::string(" ") + (list ? list : "") + " ";
  return s.find(std::string(" ") + word + " ") != std::string::npos;
}

struct Pbuffer {
  EGLDisplay dpy = x11_display();
  EGLConfig config = choose_config(dpy, EGL_PBUFFER_BIT, 24, 8);
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  EGLSurface surface = EGL_NO_SURFACE;
  Pbuffer() {
    const EGLint attribs[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    surface = eglCreatePbufferSurface(dpy, config, attribs);
    EXPECT_TRUE(eglMakeCurrent(dpy, surface, surface, ctx));
  }
  ~Pbuffer() {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroySurface(dpy, surface);
    eglDestroyContext(dpy, ctx);
  }
};

// What an eglinfo-style query prints: EGL 1.5 and OpenGL 1.5.
TEST(EglInfo, SaysEgl15AndGl15) {
  Pbuffer p;
  EXPECT_EQ(std::string(eglQueryString(p.dpy, EGL_VERSION)).rfind("1.5 ", 0), 0u);
  EXPECT_STREQ(eglQueryString(p.dpy, EGL_VENDOR), "utahgl");
  EXPECT_STREQ(eglQueryString(p.dpy, EGL_CLIENT_APIS), "OpenGL");
  for (const char* e : {"EGL_KHR_create_context", "EGL_KHR_surfaceless_context"})
    EXPECT_TRUE(has_word(eglQueryString(p.dpy, EGL_EXTENSIONS), e)) << e;
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ASSERT_NE(version, nullptr);
  EXPECT_EQ(std::string(version).rfind("1.5 ", 0), 0u) << version;
  EXPECT_NE(glGetString(GL_RENDERER), nullptr);
}

// §3.2: the X11 platform's display of a Display* is eglGetDisplay's, and the
// default display is the X server of DISPLAY.
TEST(EglX11, DefaultAndNativeDisplays) {
  EXPECT_EQ(eglGetDisplay(display()),
            eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, display(), nullptr));
  const EGLDisplay def = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  ASSERT_TRUE(eglInitialize(def, nullptr, nullptr));
  EGLint n = 0;
  const EGLint window[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_NONE};
  ASSERT_TRUE(eglChooseConfig(def, window, nullptr, 0, &n));
  EXPECT_GT(n, 0);
  EXPECT_TRUE(eglTerminate(def));
}

// Programs link both drop-in libraries: the GL functions EGL hands out are
// libGL.so.1's, and a context EGL makes current is the one they draw with.
TEST(EglX11, OneSetOfGlEntryPoints) {
  EXPECT_EQ(reinterpret_cast<void*>(eglGetProcAddress("glClear")), dlsym(RTLD_DEFAULT, "glClear"));
  EXPECT_EQ(reinterpret_cast<void*>(eglGetProcAddress("glXGetProcAddress")), nullptr);
  Pbuffer p;
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  uint8_t rgba[4] = {};
  glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ(rgba[1], 255);
  EXPECT_EQ(rgba[0], 0);
}

TEST(EglX11, WindowSurfaceErrors) {
  const EGLDisplay dpy = x11_display();
  const EGLConfig window_config = choose_config(dpy, EGL_WINDOW_BIT, 24, 8);
  const EGLConfig pixmap_config = choose_config(dpy, EGL_PIXMAP_BIT, 24, 8);
  ASSERT_NE(window_config, nullptr);
  ASSERT_NE(pixmap_config, nullptr);
  EXPECT_EQ(eglCreateWindowSurface(dpy, window_config, 0x7ffffff, nullptr), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
  ::Window win = make_window(dpy, window_config, 32, 32);
  EXPECT_EQ(eglCreateWindowSurface(dpy, pixmap_config, win, nullptr), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);  // a single-buffered configuration has no windows
  const EGLint pbuffer_attrib[] = {EGL_WIDTH, 4, EGL_NONE};
  EXPECT_EQ(eglCreateWindowSurface(dpy, window_config, win, pbuffer_attrib), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_ATTRIBUTE);
  const EGLAttrib single[] = {EGL_RENDER_BUFFER, EGL_SINGLE_BUFFER, EGL_NONE};
  const EGLSurface s = eglCreatePlatformWindowSurface(dpy, window_config, &win, single);
  ASSERT_NE(s, EGL_NO_SURFACE);
  EGLint v = 0;
  ASSERT_TRUE(eglQuerySurface(dpy, s, EGL_WIDTH, &v));  // the window's size from the start
  EXPECT_EQ(v, 32);
  ASSERT_TRUE(eglQuerySurface(dpy, s, EGL_RENDER_BUFFER, &v));
  EXPECT_EQ(v, EGL_SINGLE_BUFFER);  // the request; the context says what is used
  EXPECT_EQ(eglCreateWindowSurface(dpy, window_config, win, nullptr), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);  // §3.5.1: one surface per window
  const EGLContext ctx = eglCreateContext(dpy, window_config, EGL_NO_CONTEXT, nullptr);
  const EGLContext other = eglCreateContext(dpy, pixmap_config, EGL_NO_CONTEXT, nullptr);
  EXPECT_FALSE(eglMakeCurrent(dpy, s, s, other));
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);  // buffers laid out otherwise
  ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
  ASSERT_TRUE(eglQueryContext(dpy, ctx, EGL_RENDER_BUFFER, &v));
  EXPECT_EQ(v, EGL_BACK_BUFFER);
  // The window follows its size at the swap.
  XResizeWindow(display(), win, 48, 40);
  XSync(display(), False);
  EXPECT_TRUE(eglSwapBuffers(dpy, s));
  ASSERT_TRUE(eglQuerySurface(dpy, s, EGL_HEIGHT, &v));
  EXPECT_EQ(v, 40);
  // A window destroyed under its surface: errors, never a crash.
  XDestroyWindow(display(), win);
  XSync(display(), False);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_FALSE(eglSwapBuffers(dpy, s));
  EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
  EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  EXPECT_FALSE(eglMakeCurrent(dpy, s, s, ctx));
  EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
  EXPECT_TRUE(eglDestroySurface(dpy, s));
  EXPECT_TRUE(eglDestroyContext(dpy, ctx));
  EXPECT_TRUE(eglDestroyContext(dpy, other));
  EXPECT_TRUE(glxtest::take_errors().empty());  // utahgl's own X errors are kept from the client
}

// §3.10.2 eglCopyBuffers, and EGL_MATCH_NATIVE_PIXMAP (§3.4.1).
TEST(EglX11, PixmapsCopyAndMatch) {
  Display* x = display();
  Pbuffer p;
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Pixmap pixmap = XCreatePixmap(x, DefaultRootWindow(x), 16, 16, 24);
  const Pixmap small = XCreatePixmap(x, DefaultRootWindow(x), 8, 16, 24);
  EXPECT_TRUE(eglCopyBuffers(p.dpy, p.surface, pixmap));
  const glxtest::Image shown = glxtest::read_x(x, pixmap, 16, 16);
  ASSERT_EQ(shown.rgb.size(), 16u * 16u * 3u);
  EXPECT_EQ(shown.rgb[0], 255);
  EXPECT_EQ(shown.rgb[1], 0);
  EXPECT_FALSE(eglCopyBuffers(p.dpy, p.surface, small));
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
  EXPECT_FALSE(eglCopyBuffers(p.dpy, p.surface, 0x7ffffff));
  EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_PIXMAP);
  const EGLint match[] = {EGL_MATCH_NATIVE_PIXMAP, static_cast<EGLint>(pixmap), EGL_SURFACE_TYPE,
                          EGL_PIXMAP_BIT, EGL_NONE};
  EGLint n = 0;
  ASSERT_TRUE(eglChooseConfig(p.dpy, match, nullptr, 0, &n));
  EXPECT_GT(n, 0);
  XFreePixmap(x, pixmap);
  XFreePixmap(x, small);
  EXPECT_TRUE(glxtest::take_errors().empty());
}

}  // namespace
}  // namespace egltest
