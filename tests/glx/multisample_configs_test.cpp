// GLX_ARB_multisample (GLX 1.4 §3.3.3, §3.4): 4-sample configurations, matched and sorted
// as the spec says, and a context on one sees SAMPLE_BUFFERS 1 and SAMPLES 4.
#include <gtest/gtest.h>

#include <cstring>

#include "client.h"

namespace glxtest {
namespace {

int attribute(Display* dpy, GLXFBConfig c, int a) {
  int v = -1;
  EXPECT_EQ(glXGetFBConfigAttrib(dpy, c, a, &v), Success);
  return v;
}

TEST(MultisampleConfigs, ExtensionIsListed) {
  Display* dpy = display();
  EXPECT_NE(std::strstr(glXQueryExtensionsString(dpy, DefaultScreen(dpy)), "GLX_ARB_multisample"),
            nullptr);
}

// §3.3.3: GLX_SAMPLE_BUFFERS and GLX_SAMPLES are minimums sorted smaller first, so
// a request without them gets single-sample configurations first (of each caveat and
// buffer size, rules 1 and 3).
TEST(MultisampleConfigs, ChosenAndSorted) {
  Display* dpy = display();
  const int screen = DefaultScreen(dpy);
  int n = 0;
  const int plain[] = {GLX_DOUBLEBUFFER, True, GLX_ALPHA_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
  GLXFBConfig* all = glXChooseFBConfig(dpy, screen, plain, &n);
  ASSERT_GT(n, 0);
  EXPECT_EQ(attribute(dpy, all[0], GLX_SAMPLE_BUFFERS), 0);
  bool multisampled = false;
  for (int i = 0; i < n; ++i) {
    if (attribute(dpy, all[i], GLX_CONFIG_CAVEAT) != GLX_NONE) continue;  // rule 1 goes first
    const int s = attribute(dpy, all[i], GLX_SAMPLES);
    if (multisampled) {
      EXPECT_EQ(s, 4) << i;  // after the first, no single-sample one
    }
    multisampled = multisampled || s > 0;
  }
  EXPECT_TRUE(multisampled);
  XFree(all);
  const int four[] = {GLX_SAMPLE_BUFFERS, 1, GLX_SAMPLES, 2, GLX_DEPTH_SIZE, 24,
                      GLX_STENCIL_SIZE,   8, None};
  GLXFBConfig* ms = glXChooseFBConfig(dpy, screen, four, &n);
  ASSERT_GT(n, 0);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(attribute(dpy, ms[i], GLX_SAMPLE_BUFFERS), 1);
    EXPECT_EQ(attribute(dpy, ms[i], GLX_SAMPLES), 4);
    EXPECT_EQ(attribute(dpy, ms[i], GLX_ACCUM_RED_SIZE), 0);
  }
  XFree(ms);
}

// §3.4: glXChooseVisual with GLX_SAMPLES_ARB; glXGetConfig reports it; the context's
// framebuffer is multisampled.
TEST(MultisampleConfigs, VisualAndContext) {
  Display* dpy = display();
  int attribs[] = {
      GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, GLX_SAMPLE_BUFFERS_ARB, 1, GLX_SAMPLES_ARB, 4,
      None};
  XVisualInfo* vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
  ASSERT_NE(vi, nullptr);
  int buffers = -1, samples = -1;
  EXPECT_EQ(glXGetConfig(dpy, vi, GLX_SAMPLE_BUFFERS_ARB, &buffers), 0);
  EXPECT_EQ(glXGetConfig(dpy, vi, GLX_SAMPLES_ARB, &samples), 0);
  EXPECT_EQ(buffers, 1);
  EXPECT_EQ(samples, 4);
  GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
  ASSERT_NE(ctx, nullptr);
  XSetWindowAttributes swa{};
  swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
  ::Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 32, 32, 0, vi->depth,
                               InputOutput, vi->visual, CWColormap, &swa);
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  GLint got = -1;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &got);
  EXPECT_EQ(got, 1);
  glGetIntegerv(GL_SAMPLES, &got);
  EXPECT_EQ(got, 4);
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  XFreeColormap(dpy, swa.colormap);
  XFree(vi);
}

}  // namespace
}  // namespace glxtest
