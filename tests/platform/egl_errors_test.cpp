// EGL 1.5's error rules (§3.1 and each command's list of errors) on the
// surfaceless platform (EGL_MESA_platform_surfaceless): no X server needed.
// Every failing call returns its failure value, records the spec's error for
// eglGetError and changes nothing.
#include <gtest/gtest.h>

#define EGL_EGLEXT_PROTOTYPES  // eglGetPlatformDisplayEXT
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <thread>
#include <vector>

namespace {

EGLDisplay surfaceless() {
  return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

// An initialized surfaceless display, its first configuration and OpenGL bound.
struct Fixture : testing::Test {
  EGLDisplay dpy = surfaceless();
  EGLConfig config = nullptr;
  void SetUp() override {
    ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
    EGLint n = 0;
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT, EGL_NONE};
    ASSERT_TRUE(eglChooseConfig(dpy, attribs, &config, 1, &n));
    ASSERT_EQ(n, 1);
    ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
  }
  void TearDown() override {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(dpy);
    eglReleaseThread();
  }
  EGLSurface pbuffer(int w = 8, int h = 8) {
    const EGLint attribs[] = {EGL_WIDTH, w, EGL_HEIGHT, h, EGL_NONE};
    return eglCreatePbufferSurface(dpy, config, attribs);
  }
};

using EglErrors = Fixture;

TEST(EglDisplays, PlatformsAndTheirErrors) {
  EXPECT_EQ(eglGetError(), EGL_SUCCESS);
  EXPECT_EQ(surfaceless(), surfaceless());  // §3.2: the same display each time
  EXPECT_EQ(eglGetPlatformDisplay(0x1234, nullptr, nullptr), EGL_NO_DISPLAY);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  int native = 0;
  EXPECT_EQ(eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, &native, nullptr), EGL_NO_DISPLAY);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  const EGLAttrib unknown[] = {EGL_WIDTH, 1, EGL_NONE};
  EXPECT_EQ(eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, nullptr, unknown), EGL_NO_DISPLAY);
  EXPECT_EQ(eglGetError(), EGL_BAD_ATTRIBUTE);
  const EGLint screen[] = {EGL_PLATFORM_X11_SCREEN_KHR, 0, EGL_NONE};
  EXPECT_NE(eglGetPlatformDisplayEXT(EGL_PLATFORM_X11_KHR, nullptr, screen), EGL_NO_DISPLAY);
  EXPECT_EQ(eglGetError(), EGL_SUCCESS);
}

TEST(EglDisplays, ForeignHandlesAreBadDisplay) {
  int not_a_display = 0;
  EGLint major = -1;
  EXPECT_FALSE(eglInitialize(&not_a_display, &major, nullptr));
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
  EXPECT_EQ(major, -1);
  EXPECT_FALSE(eglTerminate(&not_a_display));
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
  EXPECT_EQ(eglQueryString(&not_a_display, EGL_VENDOR), nullptr);
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
  EXPECT_FALSE(eglMakeCurrent(&not_a_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
}

// §3.2: a display not initialized, or terminated, answers EGL_NOT_INITIALIZED,
// but releasing the current context works on it.
TEST(EglDisplays, UninitializedAndTerminated) {
  const EGLDisplay dpy = surfaceless();
  EGLint n = -1;
  EXPECT_FALSE(eglGetConfigs(dpy, nullptr, 0, &n));
  EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
  EXPECT_EQ(n, -1);
  EXPECT_EQ(eglQueryString(dpy, EGL_VERSION), nullptr);
  EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
  EGLint major = 0, minor = 0;
  ASSERT_TRUE(eglInitialize(dpy, &major, &minor));
  EXPECT_EQ(major, 1);
  EXPECT_EQ(minor, 5);
  EGLConfig config = nullptr;
  ASSERT_TRUE(eglGetConfigs(dpy, &config, 1, &n));
  ASSERT_TRUE(eglTerminate(dpy));
  EXPECT_FALSE(eglGetConfigs(dpy, nullptr, 0, &n));
  EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
  EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr), EGL_NO_CONTEXT);
  EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
  EXPECT_EQ(eglCreatePbufferSurface(dpy, config, nullptr), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_NOT_INITIALIZED);
  EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  EXPECT_TRUE(eglTerminate(dpy));  // terminating a terminated display is no error
}

TEST(EglApi, OnlyOpenGlBinds) {
  EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_NONE));  // no OpenGL ES to start with
  EXPECT_FALSE(eglBindAPI(EGL_OPENGL_ES_API));
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  EXPECT_FALSE(eglBindAPI(EGL_OPENVG_API));
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  EXPECT_FALSE(eglBindAPI(0x1234));
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_NONE));
  EXPECT_TRUE(eglBindAPI(EGL_OPENGL_API));
  EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_OPENGL_API));
  EXPECT_TRUE(eglReleaseThread());  // the thread's state back to its start
  EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_NONE));
}

TEST_F(EglErrors, NoApiBoundIsBadMatch) {
  eglReleaseThread();
  EXPECT_EQ(eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr), EGL_NO_CONTEXT);
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
}

// EGL_KHR_create_context: OpenGL 1.0-1.5, compatibility; errors as Mesa's.
TEST_F(EglErrors, ContextAttributes) {
  struct Case {
    std::vector<EGLint> attribs;
    EGLint error;
  };
  const Case cases[] = {
      {{EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 5, EGL_NONE}, EGL_SUCCESS},
      {{EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 6, EGL_NONE}, EGL_BAD_MATCH},
      {{EGL_CONTEXT_MAJOR_VERSION, 2, EGL_NONE}, EGL_BAD_MATCH},
      {{EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE},
       EGL_BAD_MATCH},
      // Below 3.2 the profile is ignored (EGL_KHR_create_context).
      {{EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE},
       EGL_SUCCESS},
      {{EGL_CONTEXT_OPENGL_PROFILE_MASK, 0x10, EGL_NONE}, EGL_BAD_ATTRIBUTE},
      {{EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE, EGL_TRUE, EGL_NONE}, EGL_BAD_MATCH},
      {{EGL_CONTEXT_OPENGL_ROBUST_ACCESS, EGL_TRUE, EGL_NONE}, EGL_BAD_MATCH},
      {{EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE, EGL_NONE}, EGL_SUCCESS},
      {{EGL_CONTEXT_FLAGS_KHR, 0x80, EGL_NONE}, EGL_BAD_ATTRIBUTE},
      {{EGL_WIDTH, 1, EGL_NONE}, EGL_BAD_ATTRIBUTE},
  };
  for (const Case& c : cases) {
    const EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, c.attribs.data());
    EXPECT_EQ(eglGetError(), c.error) << c.attribs[0] << " " << c.attribs[1];
    EXPECT_EQ(ctx != EGL_NO_CONTEXT, c.error == EGL_SUCCESS);
    if (ctx) eglDestroyContext(dpy, ctx);
  }
}

TEST_F(EglErrors, ForeignObjects) {
  int foreign = 0;
  EXPECT_EQ(eglCreateContext(dpy, &foreign, EGL_NO_CONTEXT, nullptr), EGL_NO_CONTEXT);
  EXPECT_EQ(eglGetError(), EGL_BAD_CONFIG);
  EXPECT_EQ(eglCreateContext(dpy, config, &foreign, nullptr), EGL_NO_CONTEXT);
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  EXPECT_FALSE(eglDestroyContext(dpy, &foreign));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  EXPECT_FALSE(eglDestroySurface(dpy, &foreign));
  EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
  EGLint v = -1;
  EXPECT_FALSE(eglQuerySurface(dpy, &foreign, EGL_WIDTH, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
  EXPECT_FALSE(eglQueryContext(dpy, &foreign, EGL_CONFIG_ID, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  EXPECT_FALSE(eglGetConfigAttrib(dpy, &foreign, EGL_DEPTH_SIZE, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONFIG);
  EXPECT_FALSE(eglGetConfigAttrib(dpy, static_cast<char*>(config) + 1, EGL_DEPTH_SIZE, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONFIG);
  EXPECT_FALSE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, &foreign));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  EXPECT_EQ(v, -1);
  // A destroyed surface's handle is a foreign one.
  const EGLSurface s = pbuffer();
  ASSERT_TRUE(eglDestroySurface(dpy, s));
  EXPECT_FALSE(eglDestroySurface(dpy, s));
  EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
}

TEST_F(EglErrors, MakeCurrentRules) {
  const EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  const EGLSurface s = pbuffer();
  ASSERT_NE(ctx, EGL_NO_CONTEXT);
  ASSERT_NE(s, EGL_NO_SURFACE);
  EXPECT_FALSE(eglMakeCurrent(dpy, s, EGL_NO_SURFACE, ctx));
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
  EXPECT_FALSE(eglMakeCurrent(dpy, s, s, EGL_NO_CONTEXT));
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  // EGL_KHR_surfaceless_context: current with no surface at all.
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx));
  EXPECT_EQ(eglGetCurrentContext(), ctx);
  EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), EGL_NO_SURFACE);
  EXPECT_NE(glGetString(GL_VERSION), nullptr);
  EGLint v = 0;
  ASSERT_TRUE(eglQueryContext(dpy, ctx, EGL_RENDER_BUFFER, &v));
  EXPECT_EQ(v, EGL_NONE);
  ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
  EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), s);
  EXPECT_EQ(eglGetCurrentSurface(EGL_READ), s);
  EXPECT_EQ(eglGetCurrentDisplay(), dpy);
  EXPECT_EQ(eglGetCurrentSurface(0x1234), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  // Another thread cannot take the context current to this one (§3.7.3).
  EGLint other = 0;
  std::thread([&] {
    eglBindAPI(EGL_OPENGL_API);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx);
    other = eglGetError();
  }).join();
  EXPECT_EQ(other, EGL_BAD_ACCESS);
  EXPECT_EQ(eglGetError(), EGL_SUCCESS);  // errors are per thread
  // Destroyed while current: it stays current until released (§3.7.2).
  ASSERT_TRUE(eglDestroyContext(dpy, ctx));
  ASSERT_TRUE(eglDestroySurface(dpy, s));
  EXPECT_EQ(eglGetCurrentContext(), ctx);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_FALSE(eglMakeCurrent(dpy, s, s, ctx));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}

// §3.2: eglTerminate invalidates the handles, but what is current stays
// usable (its configurations too) until released, across a new eglInitialize.
TEST_F(EglErrors, TerminatedWhileCurrent) {
  const EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  const EGLSurface s = pbuffer(4, 4);
  ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
  ASSERT_TRUE(eglTerminate(dpy));
  EXPECT_EQ(eglGetCurrentContext(), ctx);
  ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
  EGLint v = 0;
  EXPECT_FALSE(eglQueryContext(dpy, ctx, EGL_CONFIG_ID, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  EXPECT_FALSE(eglGetConfigAttrib(dpy, config, EGL_CONFIG_ID, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONFIG);  // the old list's handles are foreign now
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  uint8_t rgba[4] = {};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ(rgba[2], 255);
  EXPECT_TRUE(eglSwapBuffers(dpy, s) == EGL_FALSE);
  EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}

TEST_F(EglErrors, SwapAndSurfaceRules) {
  const EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  const EGLSurface s = pbuffer(5, 3);
  EXPECT_FALSE(eglSwapBuffers(dpy, s));  // not current (EGL 1.5 §3.10.1)
  EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
  EXPECT_FALSE(eglSwapInterval(dpy, 1));
  EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
  ASSERT_TRUE(eglMakeCurrent(dpy, s, s, ctx));
  EXPECT_TRUE(eglSwapBuffers(dpy, s));  // a pbuffer's swap does nothing
  EXPECT_TRUE(eglSwapInterval(dpy, 1));
  EGLint v = 0;
  ASSERT_TRUE(eglQuerySurface(dpy, s, EGL_WIDTH, &v));
  EXPECT_EQ(v, 5);
  ASSERT_TRUE(eglQuerySurface(dpy, s, EGL_HEIGHT, &v));
  EXPECT_EQ(v, 3);
  ASSERT_TRUE(eglQuerySurface(dpy, s, EGL_RENDER_BUFFER, &v));
  EXPECT_EQ(v, EGL_BACK_BUFFER);
  EXPECT_FALSE(eglQuerySurface(dpy, s, 0x7fff, &v));
  EXPECT_EQ(eglGetError(), EGL_BAD_ATTRIBUTE);
  EXPECT_FALSE(eglSurfaceAttrib(dpy, s, EGL_SWAP_BEHAVIOR, EGL_BUFFER_PRESERVED));
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);  // a pbuffer-only configuration: no PRESERVED bit
  EXPECT_FALSE(eglBindTexImage(dpy, s, EGL_BACK_BUFFER));
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
  const EGLint negative[] = {EGL_WIDTH, -1, EGL_NONE};
  EXPECT_EQ(eglCreatePbufferSurface(dpy, config, negative), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  const EGLint huge[] = {EGL_WIDTH, 1 << 20, EGL_HEIGHT, 1, EGL_NONE};
  EXPECT_EQ(eglCreatePbufferSurface(dpy, config, huge), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);
  const EGLint texture[] = {EGL_TEXTURE_FORMAT, EGL_TEXTURE_RGBA, EGL_NONE};
  EXPECT_EQ(eglCreatePbufferSurface(dpy, config, texture), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
  // No X windows on this platform: the configuration has no EGL_WINDOW_BIT.
  EXPECT_EQ(eglCreateWindowSurface(dpy, config, 1, nullptr), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
}

TEST_F(EglErrors, SharedObjects) {
  const EGLContext a = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  const EGLContext b = eglCreateContext(dpy, config, a, nullptr);
  ASSERT_NE(b, EGL_NO_CONTEXT);
  const EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, a));
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, b));
  EXPECT_TRUE(glIsTexture(texture));
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c));
  EXPECT_FALSE(glIsTexture(texture));
}

// §3.8: drawing is done when a command returns; a fence is signaled at once.
TEST_F(EglErrors, FenceSync) {
  EXPECT_EQ(eglCreateSync(dpy, EGL_SYNC_FENCE, nullptr), EGL_NO_SYNC);
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);  // no context current
  const EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  ASSERT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx));
  EXPECT_EQ(eglCreateSync(dpy, EGL_SYNC_CL_EVENT, nullptr), EGL_NO_SYNC);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  const EGLSync sync = eglCreateSync(dpy, EGL_SYNC_FENCE, nullptr);
  ASSERT_NE(sync, EGL_NO_SYNC);
  EXPECT_EQ(eglClientWaitSync(dpy, sync, 0, EGL_FOREVER), EGL_CONDITION_SATISFIED);
  EGLAttrib status = 0;
  ASSERT_TRUE(eglGetSyncAttrib(dpy, sync, EGL_SYNC_STATUS, &status));
  EXPECT_EQ(status, EGL_SIGNALED);
  EXPECT_TRUE(eglWaitSync(dpy, sync, 0));
  EXPECT_TRUE(eglDestroySync(dpy, sync));
  EXPECT_FALSE(eglDestroySync(dpy, sync));
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
}

TEST(EglStrings, ClientExtensionsOnNoDisplay) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  ASSERT_NE(client, nullptr);
  for (const char* e :
       {"EGL_EXT_client_extensions", "EGL_EXT_platform_base", "EGL_KHR_platform_x11",
        "EGL_EXT_platform_x11", "EGL_MESA_platform_surfaceless"})
    EXPECT_NE(std::string(client).find(e), std::string::npos) << e;
  EXPECT_STREQ(eglQueryString(EGL_NO_DISPLAY, EGL_VERSION), "1.5 utahgl");
  EXPECT_EQ(eglQueryString(EGL_NO_DISPLAY, EGL_VENDOR), nullptr);
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
}

TEST(EglProcs, EglAndGlFunctions) {
  EXPECT_EQ(eglGetProcAddress("eglGetError"),
            reinterpret_cast<__eglMustCastToProperFunctionPointerType>(&eglGetError));
  EXPECT_EQ(eglGetProcAddress("glBegin"),
            reinterpret_cast<__eglMustCastToProperFunctionPointerType>(&glBegin));
  EXPECT_NE(eglGetProcAddress("glBindBufferARB"), nullptr);
  EXPECT_EQ(eglGetProcAddress("glXGetProcAddress"), nullptr);
  EXPECT_EQ(eglGetProcAddress("eglNotAFunction"), nullptr);
  EXPECT_EQ(eglGetProcAddress(nullptr), nullptr);
}

}  // namespace
