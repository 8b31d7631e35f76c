// EGL 1.5 §3.4 (table 3.1, eglGetConfigAttrib) and §3.4.1 (eglChooseConfig:
// table 3.4's matching and the sort) on configurations like a display's; no
// X server needed.
#include <gtest/gtest.h>  // before Xlib, whose macros (None, Bool) it would trip on

#include <EGL/egl.h>

#include <vector>

#include "platform/egl/configs.h"

namespace {

using utahgl::egl::choose_configs;
using utahgl::egl::Config;
using utahgl::x11::FBConfig;

FBConfig fb(int id, bool double_buffer, int depth, int stencil, int alpha = 8, int accum = 0) {
  FBConfig c;
  c.id = id;
  c.visual_id = 0x21;
  c.visual = reinterpret_cast<Visual*>(&c);  // any non-null visual: native renderable
  c.double_buffer = double_buffer;
  c.depth_size = depth;
  c.stencil_size = stencil;
  c.alpha_size = alpha;
  c.accum_size = accum;
  return c;
}

// As x11::make_configs lists a visual's kinds (the accumulation ones dropped by EGL).
const std::vector<Config> kAll = utahgl::egl::make_configs(
    {fb(1, true, 24, 8), fb(2, true, 0, 0), fb(3, false, 24, 8), fb(4, false, 0, 0),
     fb(5, true, 24, 0), fb(6, false, 24, 0), fb(7, true, 24, 8, 8, 16), fb(8, true, 24, 8, 0),
     fb(9, true, 0, 0, 0)},
    true);

std::vector<int> chosen_ids(const std::vector<EGLint>& attribs, bool strict = false) {
  std::vector<const Config*> out;
  EGLint pixmap = -1;
  EXPECT_EQ(choose_configs(kAll, attribs.data(), strict, out, pixmap), EGL_SUCCESS);
  EXPECT_EQ(pixmap, 0);
  std::vector<int> ids;
  for (const Config* c : out) ids.push_back(c->fb.id);
  return ids;
}

EGLint value(const Config& c, EGLint attribute) {
  EGLint v = -1;
  EXPECT_TRUE(utahgl::egl::attribute(c, attribute, v)) << std::hex << attribute;
  return v;
}

TEST(EglConfigs, NoAccumulationBuffersAndSurfaceTypesByBuffering) {
  ASSERT_EQ(kAll.size(), 8u);  // id 7 has an accumulation buffer, which EGL cannot name
  for (const Config& c : kAll) {
    EXPECT_NE(c.fb.id, 7);
    const EGLint type = value(c, EGL_SURFACE_TYPE);
    EXPECT_TRUE(type & EGL_PBUFFER_BIT);
    EXPECT_EQ((type & EGL_WINDOW_BIT) != 0, c.fb.double_buffer) << c.fb.id;
    EXPECT_EQ((type & EGL_PIXMAP_BIT) != 0, !c.fb.double_buffer) << c.fb.id;
  }
  const std::vector<Config> offscreen = utahgl::egl::make_configs({fb(1, true, 24, 8)}, false);
  EXPECT_EQ(value(offscreen[0], EGL_SURFACE_TYPE), EGL_PBUFFER_BIT);
}

TEST(EglConfigs, AttributesOfTable31) {
  const Config& c = kAll[0];
  EXPECT_EQ(value(c, EGL_BUFFER_SIZE), 32);
  EXPECT_EQ(value(c, EGL_RED_SIZE), 8);
  EXPECT_EQ(value(c, EGL_ALPHA_SIZE), 8);
  EXPECT_EQ(value(c, EGL_DEPTH_SIZE), 24);
  EXPECT_EQ(value(c, EGL_STENCIL_SIZE), 8);
  EXPECT_EQ(value(c, EGL_CONFIG_ID), 1);
  EXPECT_EQ(value(c, EGL_RENDERABLE_TYPE), EGL_OPENGL_BIT);
  EXPECT_EQ(value(c, EGL_CONFORMANT), EGL_OPENGL_BIT);
  EXPECT_EQ(value(c, EGL_COLOR_BUFFER_TYPE), EGL_RGB_BUFFER);
  EXPECT_EQ(value(c, EGL_CONFIG_CAVEAT), EGL_NONE);
  EXPECT_EQ(value(c, EGL_NATIVE_VISUAL_ID), 0x21);
  EXPECT_EQ(value(c, EGL_NATIVE_RENDERABLE), EGL_TRUE);
  EXPECT_EQ(value(c, EGL_SAMPLES), 0);
  EXPECT_EQ(value(c, EGL_SAMPLE_BUFFERS), 0);
  EXPECT_EQ(value(c, EGL_BIND_TO_TEXTURE_RGBA), EGL_FALSE);
  EXPECT_EQ(value(kAll[6], EGL_BUFFER_SIZE), 24);  // id 8: no alpha
  EGLint v = 0;
  EXPECT_FALSE(utahgl::egl::attribute(c, 0x7fff, v));
}

// Rule 4 (smaller EGL_BUFFER_SIZE: RGB8 first) before rule 7 (smaller depth first,
// the reverse of GLX).
TEST(EglChooseConfig, WindowsSortedBySmallerDepthThenStencil) {
  EXPECT_EQ(chosen_ids({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE}),
            (std::vector<int>{9, 8, 2, 5, 1}));  // buffer size 24 first (rule 4)
  EXPECT_EQ(chosen_ids({EGL_DEPTH_SIZE, 1, EGL_NONE}), (std::vector<int>{8, 5, 1}));
  EXPECT_EQ(chosen_ids({EGL_STENCIL_SIZE, 1, EGL_NONE}), (std::vector<int>{8, 1}));
}

// Rule 3: more requested colour bits first; alpha asked for rules out RGB8.
TEST(EglChooseConfig, RequestedColourBitsCount) {
  EXPECT_EQ(chosen_ids({EGL_ALPHA_SIZE, 1, EGL_NONE}), (std::vector<int>{2, 5, 1}));
  EXPECT_EQ(chosen_ids({EGL_ALPHA_SIZE, 9, EGL_NONE}), (std::vector<int>{}));
  EXPECT_EQ(chosen_ids({EGL_BUFFER_SIZE, 32, EGL_NONE}), (std::vector<int>{2, 5, 1}));
}

TEST(EglChooseConfig, SurfaceTypeIsAMask) {
  EXPECT_EQ(chosen_ids({EGL_SURFACE_TYPE, EGL_PIXMAP_BIT, EGL_NONE}), (std::vector<int>{4, 6, 3}));
  EXPECT_EQ(chosen_ids({EGL_SURFACE_TYPE, EGL_PIXMAP_BIT | EGL_WINDOW_BIT, EGL_NONE}),
            (std::vector<int>{}));
  EXPECT_EQ(chosen_ids({EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                        EGL_NONE}),
            (std::vector<int>{8, 1, 3}));
}

// §3.4.1: with EGL_CONFIG_ID every other attribute is ignored.
TEST(EglChooseConfig, ConfigIdIgnoresTheRest) {
  EXPECT_EQ(chosen_ids({EGL_DEPTH_SIZE, 32, EGL_CONFIG_ID, 3, EGL_NONE}), (std::vector<int>{3}));
}

TEST(EglChooseConfig, IgnoredAttributesAndTransparency) {
  EXPECT_EQ(chosen_ids({EGL_NATIVE_VISUAL_ID, 0x99, EGL_MAX_PBUFFER_WIDTH, 1 << 20,
                        EGL_TRANSPARENT_RED_VALUE, 7, EGL_NONE}),
            chosen_ids({EGL_NONE}));
  EXPECT_EQ(chosen_ids({EGL_TRANSPARENT_TYPE, EGL_TRANSPARENT_RGB, EGL_NONE}),
            (std::vector<int>{}));
  EXPECT_EQ(chosen_ids({EGL_SAMPLE_BUFFERS, 1, EGL_NONE}), (std::vector<int>{}));
  EXPECT_EQ(chosen_ids({EGL_COLOR_BUFFER_TYPE, EGL_LUMINANCE_BUFFER, EGL_NONE}),
            (std::vector<int>{}));
}

// Table 3.4's default EGL_RENDERABLE_TYPE is EGL_OPENGL_ES_BIT, which no
// configuration has: strict, nothing matches; by default (as on Mesa, whose
// configurations all have ES bits) the OpenGL ones do.
TEST(EglChooseConfig, RenderableTypeStrictAndLenient) {
  EXPECT_EQ(chosen_ids({EGL_NONE}, true), (std::vector<int>{}));
  EXPECT_EQ(chosen_ids({EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_NONE}, true),
            (std::vector<int>{}));
  EXPECT_EQ(chosen_ids({EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE}, true),
            (std::vector<int>{9, 8, 2, 5, 1}));
  EXPECT_EQ(chosen_ids({EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE}),
            (std::vector<int>{9, 8, 2, 5, 1}));
  EXPECT_EQ(chosen_ids({EGL_NONE}), (std::vector<int>{9, 8, 2, 5, 1}));
}

TEST(EglChooseConfig, UnknownAttributeIsBadAttribute) {
  std::vector<const Config*> out;
  EGLint pixmap = 0;
  const EGLint attribs[] = {0x7fff, 1, EGL_NONE};
  EXPECT_EQ(choose_configs(kAll, attribs, false, out, pixmap), EGL_BAD_ATTRIBUTE);
  const EGLint accum[] = {EGL_CONTEXT_LOST /* an EGL enum, not an attribute */, 1, EGL_NONE};
  EXPECT_EQ(choose_configs(kAll, accum, false, out, pixmap), EGL_BAD_ATTRIBUTE);
}

TEST(EglChooseConfig, MatchNativePixmapIsHandedToTheFace) {
  std::vector<const Config*> out;
  EGLint pixmap = 0;
  const EGLint attribs[] = {EGL_MATCH_NATIVE_PIXMAP, 0x400001, EGL_NONE};
  EXPECT_EQ(choose_configs(kAll, attribs, false, out, pixmap), EGL_SUCCESS);
  EXPECT_EQ(pixmap, 0x400001);
}

}  // namespace
