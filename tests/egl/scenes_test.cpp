// The conformance scenes through EGL (X11 windows, pixmaps and pbuffers, and
// pbuffers of the surfaceless platform) and through OSMesa in the same
// process give the same pixels: the EGL face adds nothing to, and loses
// nothing from, what the pipeline draws. The program links the drop-in
// libEGL.so.1 and libGL.so.1, as xscreensaver's hacks do.
#include <gtest/gtest.h>

#include <string>

#include "egl_client.h"

namespace egltest {
namespace {

using glxtest::Frame;
using glxtest::Image;
using glxtest::scene_name;
using glxtest::scenes_named;

enum class Target { kWindow, kPixmap, kPbuffer, kSurfaceless };

struct EglResult {
  Image shown;                  // what X shows (windows, pixmaps); empty for pbuffers
  std::vector<uint8_t> pixels;  // glReadPixels of the surface, RGBA
  std::vector<uint8_t> readback;
};

EGLint surface_bit(Target t) {
  switch (t) {
    case Target::kWindow: return EGL_WINDOW_BIT;
    case Target::kPixmap: return EGL_PIXMAP_BIT;
    default: return EGL_PBUFFER_BIT;
  }
}

// The scene on a fresh context made current on a fresh surface of `t`.
EglResult render_egl(const scene& s, Target t) {
  Display* x = glxtest::display();
  const EGLDisplay dpy = t == Target::kSurfaceless ? surfaceless_display() : x11_display();
  const Frame f = glxtest::frame_of(s);
  EglResult r;
  const EGLConfig config = choose_config(dpy, surface_bit(t), f.depth_bits, f.stencil_bits);
  EXPECT_NE(config, nullptr);
  if (!config) return r;
  const EGLint version[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 5, EGL_NONE};
  const EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, version);
  EXPECT_NE(ctx, EGL_NO_CONTEXT);
  ::Window win = None;
  Pixmap pixmap = None;
  EGLSurface surface = EGL_NO_SURFACE;
  switch (t) {
    case Target::kWindow:
      win = make_window(dpy, config, f.width, f.height);
      surface = eglCreatePlatformWindowSurface(dpy, config, &win, nullptr);
      break;
    case Target::kPixmap:
      pixmap = XCreatePixmap(x, DefaultRootWindow(x), static_cast<unsigned>(f.width),
                             static_cast<unsigned>(f.height), 24);
      surface = eglCreatePixmapSurface(dpy, config, pixmap, nullptr);
      break;
    default: {
      const EGLint attribs[] = {EGL_WIDTH, f.width, EGL_HEIGHT, f.height, EGL_NONE};
      surface = eglCreatePbufferSurface(dpy, config, attribs);
      break;
    }
  }
  EXPECT_NE(surface, EGL_NO_SURFACE);
  EXPECT_TRUE(eglMakeCurrent(dpy, surface, surface, ctx));
  EXPECT_TRUE(eglSwapInterval(dpy, 0));
  glxtest::run_frame(f);
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  r.pixels = glxtest::read_gl_rgba(f.width, f.height);  // the back buffer, before the swap
  if (s.readback) {
    r.readback.resize(r.pixels.size());
    s.readback(r.readback.data(), f.width, f.height);
  }
  EXPECT_TRUE(eglSwapBuffers(dpy, surface));
  if (win || pixmap) r.shown = glxtest::read_x(x, win ? win : pixmap, f.width, f.height);
  EXPECT_TRUE(eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
  EXPECT_TRUE(eglDestroySurface(dpy, surface));
  EXPECT_TRUE(eglDestroyContext(dpy, ctx));
  if (win) XDestroyWindow(x, win);
  if (pixmap) XFreePixmap(x, pixmap);
  EXPECT_EQ(eglGetError(), EGL_SUCCESS);
  EXPECT_TRUE(glxtest::take_errors().empty());
  return r;
}

void expect_same(const scene& s, Target t) {
  const glxtest::OsmesaResult expected = glxtest::render_osmesa(glxtest::frame_of(s), &s);
  const EglResult actual = render_egl(s, t);
  if (t == Target::kWindow || t == Target::kPixmap) {
    const std::string diff = glxtest::compare(expected.image, actual.shown);
    EXPECT_TRUE(diff.empty()) << "X shows: " << diff;
  }
  const std::string diff =
      glxtest::compare(expected.image, glxtest::rgb_of(actual.pixels, s.width, s.height));
  EXPECT_TRUE(diff.empty()) << "glReadPixels: " << diff;
  if (s.readback) {
    EXPECT_EQ(expected.readback, actual.readback) << "readback() differs";
  }
}

// EGL names no accumulation buffer; scenes drawing into GL_FRONT need a
// single colour buffer, as OSMesa has (a window renders to its back buffer).
bool drawable_by_egl(const scene& s) {
  return s.accum_bits == 0 && std::string(s.name) != "drawbuffer_none";
}

std::vector<const scene*> all_scenes() {
  std::vector<const scene*> out;
  for (int i = 0; i < scene_count(); ++i)
    if (drawable_by_egl(*scene_at(i))) out.push_back(scene_at(i));
  return out;
}

// Diverse scenes for the other surfaces: lighting, primitives, clipping,
// depth, stencil, lists, arrays, buffers, bitmaps, evaluators, GLU, readback.
std::vector<const scene*> some_scenes() {
  return scenes_named({"light_spot_cutoff", "light_two_sided", "shade_smooth", "prim_triangle_fan",
                       "prim_line_loop", "clip_near", "depth_funcs", "cull_face", "lists_nested",
                       "arrays_draw_elements_interleaved", "buffers_vbo_interleaved", "bitmap_text",
                       "eval_map2_lit_fill", "glu_sphere_smooth", "readback_rgba",
                       "xform_viewport"});
}

class WindowSurface : public testing::TestWithParam<const scene*> {};
class PixmapSurface : public testing::TestWithParam<const scene*> {};
class PbufferSurface : public testing::TestWithParam<const scene*> {};
class SurfacelessPbuffer : public testing::TestWithParam<const scene*> {};

TEST_P(WindowSurface, MatchesOsmesa) { expect_same(*GetParam(), Target::kWindow); }
TEST_P(PixmapSurface, MatchesOsmesa) { expect_same(*GetParam(), Target::kPixmap); }
TEST_P(PbufferSurface, MatchesOsmesa) { expect_same(*GetParam(), Target::kPbuffer); }
TEST_P(SurfacelessPbuffer, MatchesOsmesa) { expect_same(*GetParam(), Target::kSurfaceless); }

INSTANTIATE_TEST_SUITE_P(EglScenes, WindowSurface, testing::ValuesIn(all_scenes()), scene_name);
INSTANTIATE_TEST_SUITE_P(EglScenes, PixmapSurface, testing::ValuesIn(some_scenes()), scene_name);
INSTANTIATE_TEST_SUITE_P(EglScenes, PbufferSurface, testing::ValuesIn(some_scenes()), scene_name);
INSTANTIATE_TEST_SUITE_P(EglScenes, SurfacelessPbuffer, testing::ValuesIn(some_scenes()),
                         scene_name);

}  // namespace
}  // namespace egltest
