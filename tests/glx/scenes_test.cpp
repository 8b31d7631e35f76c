// The conformance scenes through GLX (windows, a pixmap, a pbuffer) and
// through OSMesa in the same process give the same pixels: the GLX face adds
// nothing to, and loses nothing from, what the pipeline draws.
#include <gtest/gtest.h>

#include <string>

#include "client.h"

namespace glxtest {
namespace {

enum class Target { kDoubleWindow, kSingleWindow, kPixmap, kPbuffer };

struct GlxResult {
  Image shown;                  // what X shows (windows, pixmaps); empty for pbuffers
  std::vector<uint8_t> pixels;  // glReadPixels of the drawable, RGBA
  std::vector<uint8_t> readback;
};

int drawable_bit(Target t) {
  switch (t) {
    case Target::kPixmap: return GLX_PIXMAP_BIT;
    case Target::kPbuffer: return GLX_PBUFFER_BIT;
    default: return GLX_WINDOW_BIT;
  }
}

// The scene on a fresh context made current on a fresh drawable of `t`.
GlxResult render_glx(const scene& s, Target t) {
  Display* dpy = display();
  const Frame f = frame_of(s);
  GlxResult r;
  const bool double_buffer = t == Target::kDoubleWindow;
  GLXFBConfig config = choose_config(dpy, double_buffer, f.depth_bits, drawable_bit(t),
                                     f.stencil_bits, f.accum_bits);
  EXPECT_NE(config, nullptr);
  if (!config) return r;
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, nullptr, True);
  EXPECT_NE(ctx, nullptr);
  ::Window win = None;
  Pixmap pixmap = None;
  GLXDrawable drawable = None;
  switch (t) {
    case Target::kDoubleWindow:
    case Target::kSingleWindow:
      win = make_window(dpy, config, 0, 0, f.width, f.height);
      drawable = glXCreateWindow(dpy, config, win, nullptr);
      break;
    case Target::kPixmap:
      pixmap = XCreatePixmap(dpy, DefaultRootWindow(dpy), static_cast<unsigned>(f.width),
                             static_cast<unsigned>(f.height), 24);
      drawable = glXCreatePixmap(dpy, config, pixmap, nullptr);
      break;
    case Target::kPbuffer: {
      const int attribs[] = {GLX_PBUFFER_WIDTH, f.width, GLX_PBUFFER_HEIGHT, f.height, None};
      drawable = glXCreatePbuffer(dpy, config, attribs);
      break;
    }
  }
  EXPECT_NE(drawable, static_cast<GLXDrawable>(None));
  EXPECT_TRUE(glXMakeContextCurrent(dpy, drawable, drawable, ctx));
  run_frame(f);
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  r.pixels = read_gl_rgba(f.width, f.height);  // the back buffer, before it is swapped
  if (s.readback) {
    r.readback.resize(r.pixels.size());
    s.readback(r.readback.data(), f.width, f.height);
  }
  if (t == Target::kDoubleWindow) glXSwapBuffers(dpy, drawable);
  if (t != Target::kPbuffer) r.shown = read_x(dpy, win ? win : pixmap, f.width, f.height);
  EXPECT_TRUE(glXMakeContextCurrent(dpy, None, None, nullptr));
  glXDestroyContext(dpy, ctx);
  switch (t) {
    case Target::kPixmap:
      glXDestroyPixmap(dpy, drawable);
      XFreePixmap(dpy, pixmap);
      break;
    case Target::kPbuffer: glXDestroyPbuffer(dpy, drawable); break;
    default:
      glXDestroyWindow(dpy, drawable);
      XDestroyWindow(dpy, win);
      break;
  }
  EXPECT_TRUE(take_errors().empty());
  return r;
}

void expect_same(const scene& s, Target t) {
  const OsmesaResult expected = render_osmesa(frame_of(s), &s);
  const GlxResult actual = render_glx(s, t);
  if (t != Target::kPbuffer) {
    const std::string diff = compare(expected.image, actual.shown);
    EXPECT_TRUE(diff.empty()) << "X shows: " << diff;
  }
  const std::string diff = compare(expected.image, rgb_of(actual.pixels, s.width, s.height));
  EXPECT_TRUE(diff.empty()) << "glReadPixels: " << diff;
  if (s.readback) {
    EXPECT_EQ(expected.readback, actual.readback) << "the scene's readback() output differs";
  }
}

// Scenes that draw into GL_FRONT (§4.2.1) are drawn for a single colour
// buffer, as OSMesa has: on a double-buffered window the front is a buffer of
// its own, neither read back nor shown by the swap. They run on the
// single-buffered drawables instead (some_scenes).
bool draws_front(const scene& s) { return std::string(s.name) == "drawbuffer_none"; }

std::vector<const scene*> all_scenes() {
  std::vector<const scene*> out;
  for (int i = 0; i < scene_count(); ++i)
    if (!draws_front(*scene_at(i))) out.push_back(scene_at(i));
  return out;
}

// Diverse scenes for the drawables besides double-buffered windows: lighting,
// primitives, clipping, depth, lists, arrays, buffers, bitmaps and the raster
// position, evaluators, GLU, readback, accumulation, colour buffer selection.
std::vector<const scene*> some_scenes() {
  return scenes_named({"light_spot_cutoff",
                       "light_two_sided",
                       "shade_smooth",
                       "prim_triangle_fan",
                       "prim_line_loop",
                       "clip_near",
                       "clip_behind_eye",
                       "depth_funcs",
                       "cull_face",
                       "accum_mult_add",
                       "lists_nested",
                       "lists_bitmap_text",
                       "arrays_draw_elements_interleaved",
                       "buffers_vbo_interleaved",
                       "bitmap_text",
                       "bitmap_raster_lit",
                       "eval_map2_lit_fill",
                       "glu_sphere_smooth",
                       "readback_rgba",
                       "xform_viewport",
                       "drawbuffer_none"});
}

class DoubleBufferedWindow : public testing::TestWithParam<const scene*> {};
class SingleBufferedWindow : public testing::TestWithParam<const scene*> {};
class GlxPixmap : public testing::TestWithParam<const scene*> {};
class Pbuffer : public testing::TestWithParam<const scene*> {};

TEST_P(DoubleBufferedWindow, MatchesOsmesa) { expect_same(*GetParam(), Target::kDoubleWindow); }
TEST_P(SingleBufferedWindow, MatchesOsmesa) { expect_same(*GetParam(), Target::kSingleWindow); }
TEST_P(GlxPixmap, MatchesOsmesa) { expect_same(*GetParam(), Target::kPixmap); }
TEST_P(Pbuffer, MatchesOsmesa) { expect_same(*GetParam(), Target::kPbuffer); }

INSTANTIATE_TEST_SUITE_P(Scenes, DoubleBufferedWindow, testing::ValuesIn(all_scenes()), scene_name);
INSTANTIATE_TEST_SUITE_P(Scenes, SingleBufferedWindow, testing::ValuesIn(some_scenes()),
                         scene_name);
INSTANTIATE_TEST_SUITE_P(Scenes, GlxPixmap, testing::ValuesIn(some_scenes()), scene_name);
INSTANTIATE_TEST_SUITE_P(Scenes, Pbuffer, testing::ValuesIn(some_scenes()), scene_name);

}  // namespace
}  // namespace glxtest
