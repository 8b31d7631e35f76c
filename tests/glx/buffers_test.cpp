// The colour buffers of a double-buffered window (GLX 1.4 §2.2, GL 1.5
// §4.2.1, §4.3.2): front and back are separate images; DRAW_BUFFER picks
// which are written, READ_BUFFER which is read; glFlush shows front
// rendering, glXSwapBuffers the back. And the accumulation configurations.
#include <gtest/gtest.h>

#include <array>

#include "client.h"

namespace glxtest {
namespace {

constexpr int kSize = 16;

using Rgb = std::array<int, 3>;

// A 24-bit depth buffer with it.
struct DoubleWindow : CurrentWindow {
  DoubleWindow() : CurrentWindow(kSize, kSize, 24) {}
};

void clear_to(GLenum buffer, float r, float g, float b) {
  glDrawBuffer(buffer);
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

// The centre pixel of `buffer`, as glReadPixels reads it.
Rgb read_centre(GLenum buffer) {
  glReadBuffer(buffer);
  const std::vector<uint8_t> rgba = read_gl_rgba(kSize, kSize);
  const size_t at = (static_cast<size_t>(kSize / 2) * kSize + kSize / 2) * 4;
  return {rgba[at], rgba[at + 1], rgba[at + 2]};
}

// The centre pixel of what X shows.
Rgb shown_centre(const DoubleWindow& w) {
  const Image shown = read_x(w.dpy, w.win, kSize, kSize);
  if (shown.rgb.empty()) return {-1, -1, -1};
  const size_t at = (static_cast<size_t>(kSize / 2) * kSize + kSize / 2) * 3;
  return {shown.rgb[at], shown.rgb[at + 1], shown.rgb[at + 2]};
}

void quad(float r, float g, float b) {
  glColor3f(r, g, b);
  glRectf(2, 2, kSize - 2, kSize - 2);
}

TEST(Buffers, FrontAndBackAreSeparate) {
  DoubleWindow w;
  clear_to(GL_BACK, 1, 0, 0);
  clear_to(GL_FRONT, 0, 1, 0);
  quad(0, 0, 1);  // into the front only
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{255, 0, 0}));
  EXPECT_EQ(read_centre(GL_BACK_LEFT), (Rgb{255, 0, 0}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{0, 0, 255}));
  EXPECT_EQ(read_centre(GL_FRONT_LEFT), (Rgb{0, 0, 255}));
  EXPECT_EQ(read_centre(GL_LEFT), (Rgb{0, 0, 255}));  // §4.3.2: LEFT reads the front
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(take_errors().empty());
}

// §4.2.1: FRONT_AND_BACK and LEFT write both; clears too (§4.2.3).
TEST(Buffers, FrontAndBackWritesBoth) {
  DoubleWindow w;
  clear_to(GL_FRONT_AND_BACK, 0, 1, 0);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{0, 255, 0}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{0, 255, 0}));
  glDrawBuffer(GL_LEFT);
  quad(1, 0, 1);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{255, 0, 255}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{255, 0, 255}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Each buffer blends with its own contents (§4.1.7), after one depth test
// (§4.1.6): a quad drawn into both with GL_LESS and depth writes passes in
// both, though the first buffer's fragments have written the depth.
TEST(Buffers, FrontAndBackBlendsEachAfterOneDepthTest) {
  DoubleWindow w;
  clear_to(GL_BACK, 1, 0, 0);
  clear_to(GL_FRONT, 0, 1, 0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glDrawBuffer(GL_FRONT_AND_BACK);
  quad(0, 0, 1);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{255, 0, 255}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{0, 255, 255}));
  // The depth buffer has the quad's z: the same quad again fails GL_LESS in both.
  glDisable(GL_BLEND);
  quad(1, 1, 1);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{255, 0, 255}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{0, 255, 255}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(take_errors().empty());
}

// §4.2.4: GL_RETURN writes every buffer drawn; GL_LOAD reads READ_BUFFER's.
TEST(Buffers, AccumulationReadsTheReadBufferAndReturnsToEveryDrawBuffer) {
  Display* dpy = display();
  const int attribs[] = {GLX_DOUBLEBUFFER, True, GLX_ACCUM_RED_SIZE, 1, None};
  int n = 0;
  GLXFBConfig* configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
  ASSERT_GT(n, 0);
  const GLXFBConfig config = configs[0];
  XFree(configs);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, nullptr, True);
  const ::Window win = make_window(dpy, config, 0, 0, kSize, kSize);
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  GLint bits = 0;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  EXPECT_EQ(bits, 16);
  clear_to(GL_BACK, 1, 0, 0);
  clear_to(GL_FRONT, 0, 1, 0);
  glReadBuffer(GL_FRONT);
  glAccum(GL_LOAD, 1.0f);  // the front's green
  glDrawBuffer(GL_BACK);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{0, 255, 0}));
  clear_to(GL_BACK, 0, 0, 1);
  glReadBuffer(GL_BACK);
  glAccum(GL_LOAD, 1.0f);  // the back's blue
  glDrawBuffer(GL_FRONT_AND_BACK);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{0, 0, 255}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{0, 0, 255}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  EXPECT_TRUE(take_errors().empty());
}

// §4.3.3: CopyPixels reads READ_BUFFER's buffer: front to back here.
TEST(Buffers, CopyPixelsFromFrontToBack) {
  DoubleWindow w;
  clear_to(GL_BACK, 1, 0, 0);
  clear_to(GL_FRONT, 0, 1, 0);
  glReadBuffer(GL_FRONT);
  glDrawBuffer(GL_BACK);
  glRasterPos2i(0, 0);
  glCopyPixels(0, 0, kSize, kSize, GL_COLOR);
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{0, 255, 0}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Front rendering reaches the window at glFlush; the back only at the swap,
// which makes it the front (and keeps it in the back).
TEST(Buffers, FlushShowsTheFrontAndSwapTheBack) {
  DoubleWindow w;
  clear_to(GL_FRONT_AND_BACK, 0, 0, 0);
  glXSwapBuffers(w.dpy, w.win);
  EXPECT_EQ(shown_centre(w), (Rgb{0, 0, 0}));
  clear_to(GL_BACK, 1, 0, 0);
  glFlush();
  EXPECT_EQ(shown_centre(w), (Rgb{0, 0, 0}));  // the back is not shown
  clear_to(GL_FRONT, 0, 1, 0);
  glFlush();
  EXPECT_EQ(shown_centre(w), (Rgb{0, 255, 0}));
  glXSwapBuffers(w.dpy, w.win);
  EXPECT_EQ(shown_centre(w), (Rgb{255, 0, 0}));
  EXPECT_EQ(read_centre(GL_FRONT), (Rgb{255, 0, 0}));
  EXPECT_EQ(read_centre(GL_BACK), (Rgb{255, 0, 0}));
  EXPECT_TRUE(take_errors().empty());
}

// The accumulation configurations: 16 bits per component, as Mesa's
// llvmpipe offers, listed after the others (GLX_SLOW_CONFIG, as Mesa's).
TEST(Buffers, AccumulationConfigs) {
  Display* dpy = display();
  const int screen = DefaultScreen(dpy);
  int all = 0;
  GLXFBConfig* configs = glXGetFBConfigs(dpy, screen, &all);
  ASSERT_GT(all, 0);
  int with_accum = 0, multisampled = 0;
  for (int i = 0; i < all; ++i) {
    int red = -1, green = -1, blue = -1, alpha = -1, caveat = 0;
    glXGetFBConfigAttrib(dpy, configs[i], GLX_ACCUM_RED_SIZE, &red);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_ACCUM_GREEN_SIZE, &green);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_ACCUM_BLUE_SIZE, &blue);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_ACCUM_ALPHA_SIZE, &alpha);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_CONFIG_CAVEAT, &caveat);
    EXPECT_TRUE(red == 0 || red == 16) << red;
    EXPECT_EQ(green, red);
    EXPECT_EQ(blue, red);
    EXPECT_EQ(alpha, red);
    EXPECT_EQ(caveat, red ? GLX_SLOW_CONFIG : GLX_NONE);
    with_accum += red > 0;
    int samples = -1;
    glXGetFBConfigAttrib(dpy, configs[i], GLX_SAMPLES, &samples);
    multisampled += samples > 0;
    if (samples > 0) {
      EXPECT_EQ(red, 0);  // no accumulation with samples, as llvmpipe offers them
    }
  }
  XFree(configs);
  // Every single-sample kind of buffers with and without, and those without again
  // with 4 samples.
  EXPECT_EQ(with_accum * 2, all - multisampled);
  EXPECT_EQ(multisampled, with_accum);
  // §3.3.3: with no accumulation asked, the configurations without come first.
  int n = 0;
  const int plain[] = {GLX_DOUBLEBUFFER, True, None};
  configs = glXChooseFBConfig(dpy, screen, plain, &n);
  ASSERT_GT(n, 0);
  int accum = -1;
  glXGetFBConfigAttrib(dpy, configs[0], GLX_ACCUM_RED_SIZE, &accum);
  EXPECT_EQ(accum, 0);
  XFree(configs);
  const int too_deep[] = {GLX_ACCUM_ALPHA_SIZE, 17, None};
  EXPECT_EQ(glXChooseFBConfig(dpy, screen, too_deep, &n), nullptr);
  // §3.4: glXChooseVisual's choice answers glXGetConfig.
  int visual_attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_ACCUM_RED_SIZE, 8, None};
  XVisualInfo* vi = glXChooseVisual(dpy, screen, visual_attribs);
  ASSERT_NE(vi, nullptr);
  int value = -1;
  EXPECT_EQ(glXGetConfig(dpy, vi, GLX_ACCUM_BLUE_SIZE, &value), Success);
  EXPECT_EQ(value, 16);
  XFree(vi);
  EXPECT_TRUE(take_errors().empty());
}

// GLX 1.4 §3.3.3: configurations without alpha bitplanes are offered, and
// chosen first when alpha is not asked for (rule 3, the smaller
// GLX_BUFFER_SIZE). GL 1.5 §4.3.2: with no alpha, A reads as 1; §4.1.7 blends
// with a destination alpha of 1, and §3.8.2 copies A = 1 into textures.
TEST(Buffers, ConfigurationsWithoutAlphaReadAlphaAsOne) {
  Display* dpy = display();
  const int screen = DefaultScreen(dpy);
  const int rgb[] = {GLX_RED_SIZE, 1,   GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1, GLX_DOUBLEBUFFER,
                     True,         None};
  int n = 0;
  GLXFBConfig* configs = glXChooseFBConfig(dpy, screen, rgb, &n);
  ASSERT_GT(n, 0);
  const GLXFBConfig config = configs[0];
  XFree(configs);
  int alpha = -1, buffer = -1;
  glXGetFBConfigAttrib(dpy, config, GLX_ALPHA_SIZE, &alpha);
  glXGetFBConfigAttrib(dpy, config, GLX_BUFFER_SIZE, &buffer);
  EXPECT_EQ(alpha, 0);
  EXPECT_EQ(buffer, 24);
  const int rgba[] = {GLX_ALPHA_SIZE, 1, None};
  configs = glXChooseFBConfig(dpy, screen, rgba, &n);
  ASSERT_GT(n, 0);
  glXGetFBConfigAttrib(dpy, configs[0], GLX_ALPHA_SIZE, &alpha);
  glXGetFBConfigAttrib(dpy, configs[0], GLX_BUFFER_SIZE, &buffer);
  EXPECT_EQ(alpha, 8);
  EXPECT_EQ(buffer, 32);
  XFree(configs);

  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, nullptr, True);
  const ::Window win = make_window(dpy, config, 0, 0, kSize, kSize);
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  GLint bits = -1;
  glGetIntegerv(GL_ALPHA_BITS, &bits);
  EXPECT_EQ(bits, 0);
  glGetIntegerv(GL_RED_BITS, &bits);
  EXPECT_EQ(bits, 8);
  glClearColor(0.2f, 0.4f, 0.6f, 0.0f);  // 51, 102, 153; the alpha has nowhere to go
  glClear(GL_COLOR_BUFFER_BIT);
  const size_t centre = (static_cast<size_t>(kSize / 2) * kSize + kSize / 2) * 4;
  std::vector<uint8_t> px = read_gl_rgba(kSize, kSize);
  EXPECT_EQ((std::array<int, 4>{px[centre], px[centre + 1], px[centre + 2], px[centre + 3]}),
            (std::array<int, 4>{51, 102, 153, 255}));
  // (1 - A_d) * red + A_d * destination keeps the destination when A_d is 1.
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
  glColor4f(1, 0, 0, 1);
  glRectf(-1, -1, 1, 1);
  glDisable(GL_BLEND);
  px = read_gl_rgba(kSize, kSize);
  EXPECT_EQ((std::array<int, 4>{px[centre], px[centre + 1], px[centre + 2], px[centre + 3]}),
            (std::array<int, 4>{51, 102, 153, 255}));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  std::array<uint8_t, 64> texels{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ((std::array<int, 4>{texels[20], texels[21], texels[22], texels[23]}),
            (std::array<int, 4>{51, 102, 153, 255}));
  glXSwapBuffers(dpy, win);
  const Image shown = read_x(dpy, win, kSize, kSize);
  ASSERT_FALSE(shown.rgb.empty());
  const size_t at = (static_cast<size_t>(kSize / 2) * kSize + kSize / 2) * 3;
  EXPECT_EQ((Rgb{shown.rgb[at], shown.rgb[at + 1], shown.rgb[at + 2]}), (Rgb{51, 102, 153}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  EXPECT_TRUE(take_errors().empty());
}

}  // namespace
}  // namespace glxtest
