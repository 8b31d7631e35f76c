// Issue 4's bad-input rules: nothing crashes, what cannot be had is NULL or
// False, and the X error the server would send reaches the client's handler.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "client.h"

namespace glxtest {
namespace {

TEST(BadInput, NoDisplay) {
  EXPECT_EQ(XOpenDisplay(":65000"), nullptr);  // Xvfb's range ends far below
  int error_base = -1, event_base = -1, major = -1, minor = -1, n = -1;
  EXPECT_FALSE(glXQueryExtension(nullptr, &error_base, &event_base));
  EXPECT_FALSE(glXQueryVersion(nullptr, &major, &minor));
  EXPECT_EQ(glXQueryExtensionsString(nullptr, 0), nullptr);
  EXPECT_EQ(glXQueryServerString(nullptr, 0, GLX_VENDOR), nullptr);
  int attribs[] = {GLX_RGBA, None};
  EXPECT_EQ(glXChooseVisual(nullptr, 0, attribs), nullptr);
  EXPECT_EQ(glXChooseFBConfig(nullptr, 0, nullptr, &n), nullptr);
  EXPECT_EQ(n, 0);
  n = -1;
  EXPECT_EQ(glXGetFBConfigs(nullptr, 0, &n), nullptr);
  EXPECT_EQ(n, 0);
  EXPECT_EQ(glXCreateNewContext(nullptr, nullptr, GLX_RGBA_TYPE, nullptr, True), nullptr);
  EXPECT_EQ(glXCreateContext(nullptr, nullptr, nullptr, True), nullptr);
  EXPECT_FALSE(glXMakeCurrent(nullptr, None, nullptr));
  EXPECT_FALSE(glXMakeContextCurrent(nullptr, 1, 1, nullptr));
  glXSwapBuffers(nullptr, 1);
  glXDestroyContext(nullptr, nullptr);
  glXDestroyPixmap(nullptr, 1);
  glXUseXFont(1, 32, 96, 1);
  EXPECT_EQ(glXGetCurrentContext(), nullptr);
  EXPECT_EQ(glXGetCurrentDisplay(), nullptr);
  EXPECT_TRUE(take_errors().empty());
}

TEST(BadInput, VisualsNotOffered) {
  Display* dpy = display();
  const int screen = DefaultScreen(dpy);
  int offered[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, None};
  XVisualInfo* vi = glXChooseVisual(dpy, screen, offered);
  EXPECT_NE(vi, nullptr);  // the request is right, so its variants below can fail
  if (vi) XFree(vi);
  int stencil[] = {GLX_RGBA, GLX_STENCIL_SIZE, 9, None};  // 8 bits is the most offered
  int color_index[] = {GLX_BUFFER_SIZE, 8, None};
  int samples[] = {GLX_RGBA, GLX_SAMPLE_BUFFERS, 1, GLX_SAMPLES, 8, None};  // 4 is the most
  int accum[] = {GLX_RGBA, GLX_ACCUM_RED_SIZE, 17, None};  // 16 bits is the most offered
  int stereo[] = {GLX_RGBA, GLX_STEREO, None};
  for (int* attribs : {stencil, color_index, samples, accum, stereo})
    EXPECT_EQ(glXChooseVisual(dpy, screen, attribs), nullptr)
        << "attribute 0x" << std::hex << attribs[attribs[0] == GLX_RGBA];
  EXPECT_TRUE(take_errors().empty());
}

TEST(BadInput, ConfigsNotOffered) {
  Display* dpy = display();
  const int screen = DefaultScreen(dpy);
  int n = 0;
  const int offered[] = {
      GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, None};
  GLXFBConfig* configs = glXChooseFBConfig(dpy, screen, offered, &n);
  EXPECT_GT(n, 0);
  if (configs) XFree(configs);
  const int stencil[] = {GLX_STENCIL_SIZE, 9, None};
  const int color_index[] = {GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT, None};
  const int samples[] = {GLX_SAMPLE_BUFFERS, 1, GLX_SAMPLES, 8, None};  // 4 is the most offered
  const int accum[] = {GLX_ACCUM_RED_SIZE, 17, None};
  for (const int* attribs : {stencil, color_index, samples, accum}) {
    n = -1;
    EXPECT_EQ(glXChooseFBConfig(dpy, screen, attribs, &n), nullptr)
        << "attribute 0x" << std::hex << attribs[0];
    EXPECT_EQ(n, 0);
  }
  EXPECT_TRUE(take_errors().empty());
}

GLXContext new_context(Display* dpy) {
  return glXCreateNewContext(dpy, choose_config(dpy, true, 24, GLX_WINDOW_BIT), GLX_RGBA_TYPE,
                             nullptr, True);
}

void expect_one_error(int code, const char* what) {
  const auto errors = take_errors();
  ASSERT_EQ(errors.size(), 1u) << what;
  EXPECT_EQ(errors[0].error_code, code) << what;
}

TEST(BadInput, MakeCurrentOnDestroyedWindow) {
  Display* dpy = display();
  GLXFBConfig config = choose_config(dpy, true, 24, GLX_WINDOW_BIT);
  GLXContext ctx = new_context(dpy);
  ASSERT_NE(ctx, nullptr);
  // A window never made current, and one that was.
  ::Window never = make_window(dpy, config, 0, 0, 32, 32);
  ::Window once = make_window(dpy, config, 40, 0, 32, 32);
  ASSERT_TRUE(glXMakeCurrent(dpy, once, ctx));
  ASSERT_TRUE(glXMakeCurrent(dpy, None, nullptr));
  XDestroyWindow(dpy, never);
  XDestroyWindow(dpy, once);
  XSync(dpy, False);
  EXPECT_TRUE(take_errors().empty());
  EXPECT_FALSE(glXMakeCurrent(dpy, never, ctx));
  expect_one_error(glx_error_base() + GLXBadDrawable, "never current");
  EXPECT_FALSE(glXMakeContextCurrent(dpy, once, once, ctx));
  expect_one_error(glx_error_base() + GLXBadDrawable, "once current");
  EXPECT_EQ(glXGetCurrentContext(), nullptr);
  glXDestroyContext(dpy, ctx);
}

TEST(BadInput, SwapOnDestroyedWindow) {
  Display* dpy = display();
  GLXFBConfig config = choose_config(dpy, true, 24, GLX_WINDOW_BIT);
  GLXContext ctx = new_context(dpy);
  ::Window win = make_window(dpy, config, 0, 0, 32, 32);
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  glClear(GL_COLOR_BUFFER_BIT);
  XDestroyWindow(dpy, win);
  XSync(dpy, False);
  glXSwapBuffers(dpy, win);
  expect_one_error(glx_error_base() + GLXBadDrawable, "swap");
  glXSwapBuffers(dpy, win);  // and again, now that it is known gone
  expect_one_error(glx_error_base() + GLXBadDrawable, "second swap");
  glClear(GL_COLOR_BUFFER_BIT);  // drawing still goes somewhere harmless
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(glXMakeCurrent(dpy, None, nullptr));
  glXDestroyContext(dpy, ctx);
  take_errors();
}

// XCloseDisplay under a current context: its drawing goes nowhere, harmlessly.
TEST(BadInput, DisplayClosedUnderCurrentContext) {
  Display* other = XOpenDisplay(nullptr);
  ASSERT_NE(other, nullptr);
  XSetErrorHandler(nullptr);  // the other connection's errors are none of ours
  install_error_handler();
  GLXFBConfig config = choose_config(other, true, 24, GLX_WINDOW_BIT);
  GLXContext ctx = glXCreateNewContext(other, config, GLX_RGBA_TYPE, nullptr, True);
  ::Window win = make_window(other, config, 0, 0, 64, 64);
  ASSERT_TRUE(glXMakeCurrent(other, win, ctx));
  glClear(GL_COLOR_BUFFER_BIT);
  XCloseDisplay(other);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  glFinish();
  std::vector<uint8_t> pixels = read_gl_rgba(64, 64);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(glXMakeCurrent(display(), None, nullptr));
  EXPECT_EQ(glXGetCurrentContext(), nullptr);
}

TEST(BadInput, CreateContextAttribsVersionsNotOffered) {
  Display* dpy = display();
  auto create = reinterpret_cast<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
      glXGetProcAddress(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")));
  ASSERT_NE(create, nullptr);
  GLXFBConfig config = choose_config(dpy, true, 24, GLX_WINDOW_BIT);
  const int v15[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
  GLXContext ok = create(dpy, config, nullptr, True, v15);
  EXPECT_NE(ok, nullptr);
  EXPECT_TRUE(take_errors().empty());
  if (ok) glXDestroyContext(dpy, ok);
  for (int major : {2, 3}) {
    const int minor = major == 2 ? 1 : 3;
    const int attribs[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, major, GLX_CONTEXT_MINOR_VERSION_ARB,
                           minor, None};
    EXPECT_EQ(create(dpy, config, nullptr, True, attribs), nullptr) << major << "." << minor;
    expect_one_error(BadMatch, "version");
  }
}

// Every gl* and glX* function the library exports is found by name, as that
// very function; names it does not have are NULL.
TEST(GetProcAddress, EveryExportedName) {
  const char* list = std::getenv("GLXTEST_EXPORTS");
  if (!list) GTEST_SKIP() << "GLXTEST_EXPORTS (the library's exported names) not set";
  std::ifstream in(list);
  std::string name;
  int names = 0;
  while (in >> name) {
    if (name.rfind("gl", 0) != 0) continue;  // OSMesa* are OSMesaGetProcAddress's
    ++names;
    const void* exported = dlsym(RTLD_DEFAULT, name.c_str());
    const auto* n = reinterpret_cast<const GLubyte*>(name.c_str());
    EXPECT_EQ(reinterpret_cast<void*>(glXGetProcAddress(n)), exported) << name;
    EXPECT_EQ(reinterpret_cast<void*>(glXGetProcAddressARB(n)), exported) << name;
  }
  EXPECT_GT(names, 400);
}

TEST(GetProcAddress, UnknownNamesAreNull) {
  for (const char* name : {"", "gl", "glX", "glBeginn", "glXNotAFunction", "glXUseXFontARB",
                           "OSMesaCreateContext", "XOpenDisplay"}) {
    EXPECT_EQ(glXGetProcAddress(reinterpret_cast<const GLubyte*>(name)), nullptr) << name;
  }
  EXPECT_EQ(glXGetProcAddress(nullptr), nullptr);
}

}  // namespace
}  // namespace glxtest
