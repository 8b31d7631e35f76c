// GLX 1.4 §3.3.3 (glXChooseFBConfig, table 3.4) and §3.4 (glXChooseVisual) on a
// set of configurations like the ones a display gets; no X server needed.
#include <gtest/gtest.h>  // before Xlib, whose macros (None, Bool) it would trip on

#include <GL/glx.h>

#include <vector>

#include "platform/glx/configs.h"

namespace {

using utahgl::glx::choose_configs;
using utahgl::glx::choose_visual_config;
using utahgl::glx::FBConfig;

FBConfig config(int id, bool double_buffer, int depth, int stencil, int accum = 0) {
  FBConfig c;
  c.id = id;
  c.visual_id = 0x21 + id;
  c.double_buffer = double_buffer;
  c.depth_size = depth;
  c.stencil_size = stencil;
  c.accum_size = accum;
  return c;
}

// In the order make_configs lists them: six kinds, then each with a 16-bit
// accumulation buffer.
const std::vector<FBConfig> kAll = {
    config(1, true, 24, 8),      config(2, true, 0, 0),       config(3, false, 24, 8),
    config(4, false, 0, 0),      config(5, true, 24, 0),      config(6, false, 24, 0),
    config(7, true, 24, 8, 16),  config(8, true, 0, 0, 16),   config(9, false, 24, 8, 16),
    config(10, false, 0, 0, 16), config(11, true, 24, 0, 16), config(12, false, 24, 0, 16)};

std::vector<int> chosen_ids(const std::vector<int>& attribs) {
  std::vector<const FBConfig*> out;
  EXPECT_TRUE(choose_configs(kAll, attribs.data(), out));
  std::vector<int> ids;
  for (const FBConfig* c : out) ids.push_back(c->id);
  return ids;
}

TEST(GlxConfigs, DefaultsMatchEveryConfigInTheSortOrderOfSection333) {
  // DOUBLEBUFFER defaults to DONT_CARE. Rule 1: no caveat before
  // GLX_SLOW_CONFIG (the accumulation ones); rule 4: single-buffered first;
  // rule 6: larger DEPTH_SIZE; rule 7: smaller STENCIL_SIZE; then the ID.
  EXPECT_EQ(chosen_ids({None}), (std::vector<int>{6, 3, 4, 5, 1, 2, 12, 9, 10, 11, 7, 8}));
  std::vector<const FBConfig*> out;
  EXPECT_TRUE(choose_configs(kAll, nullptr, out));
  EXPECT_EQ(out.size(), 12u);
}

TEST(GlxConfigs, AccumulationMinimumAndSort) {
  // Rule 8 counts requested components only, so the accumulation configs
  // sort among themselves by the other rules.
  EXPECT_EQ(chosen_ids({GLX_ACCUM_RED_SIZE, 1, None}), (std::vector<int>{12, 9, 10, 11, 7, 8}));
  EXPECT_EQ(chosen_ids({GLX_ACCUM_ALPHA_SIZE, 16, GLX_DOUBLEBUFFER, True, GLX_DEPTH_SIZE, 1,
                        GLX_STENCIL_SIZE, 1, None}),
            (std::vector<int>{7}));
  EXPECT_TRUE(chosen_ids({GLX_ACCUM_GREEN_SIZE, 17, None}).empty());
  EXPECT_EQ(chosen_ids({GLX_CONFIG_CAVEAT, GLX_NONE, None}), (std::vector<int>{6, 3, 4, 5, 1, 2}));
  EXPECT_EQ(chosen_ids({GLX_CONFIG_CAVEAT, GLX_SLOW_CONFIG, GLX_DOUBLEBUFFER, False, None}),
            (std::vector<int>{12, 9, 10}));
}

TEST(GlxConfigs, ExactAndMinimumCriteria) {
  EXPECT_EQ(chosen_ids({GLX_DOUBLEBUFFER, True, None}), (std::vector<int>{5, 1, 2, 11, 7, 8}));
  EXPECT_EQ(chosen_ids({GLX_DOUBLEBUFFER, False, GLX_DEPTH_SIZE, 1, None}),
            (std::vector<int>{6, 3, 12, 9}));
  EXPECT_EQ(chosen_ids({GLX_STENCIL_SIZE, 1, None}), (std::vector<int>{3, 1, 9, 7}));
  EXPECT_EQ(chosen_ids({GLX_RED_SIZE, 8, GLX_ALPHA_SIZE, 8, None}).size(), 12u);
  EXPECT_TRUE(chosen_ids({GLX_RED_SIZE, 9, None}).empty());
  EXPECT_TRUE(chosen_ids({GLX_STENCIL_SIZE, 9, None}).empty());
  EXPECT_TRUE(chosen_ids({GLX_SAMPLES, 4, None}).empty());
  EXPECT_TRUE(chosen_ids({GLX_STEREO, True, None}).empty());
  EXPECT_EQ(chosen_ids({GLX_DEPTH_SIZE, static_cast<int>(GLX_DONT_CARE), None}).size(), 12u);
}

TEST(GlxConfigs, MaskCriteria) {
  EXPECT_EQ(chosen_ids({GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT | GLX_PIXMAP_BIT, None}).size(), 12u);
  EXPECT_TRUE(chosen_ids({GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT, None}).empty());
}

TEST(GlxConfigs, ConfigIdIgnoresEverythingElse) {
  EXPECT_EQ(chosen_ids({GLX_FBCONFIG_ID, 4, GLX_DOUBLEBUFFER, True, None}), (std::vector<int>{4}));
}

TEST(GlxConfigs, UndefinedAttributeChoosesNothing) {
  std::vector<const FBConfig*> out;
  const int attribs[] = {0x7fff, 1, None};
  EXPECT_FALSE(choose_configs(kAll, attribs, out));
}

TEST(GlxConfigs, AttributesOfTable31) {
  int v = -1;
  const FBConfig& c = kAll[2];
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_DOUBLEBUFFER, v));
  EXPECT_EQ(v, False);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_DEPTH_SIZE, v));
  EXPECT_EQ(v, 24);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_BUFFER_SIZE, v));
  EXPECT_EQ(v, 32);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_VISUAL_ID, v));
  EXPECT_EQ(v, 0x24);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_RENDER_TYPE, v));
  EXPECT_EQ(v, GLX_RGBA_BIT);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_X_VISUAL_TYPE, v));
  EXPECT_EQ(v, GLX_TRUE_COLOR);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_ACCUM_RED_SIZE, v));
  EXPECT_EQ(v, 0);
  ASSERT_TRUE(utahgl::glx::attribute(c, GLX_CONFIG_CAVEAT, v));
  EXPECT_EQ(v, GLX_NONE);
  EXPECT_FALSE(utahgl::glx::attribute(c, 0x7fff, v));
  const FBConfig& a = kAll[8];
  for (int attribute :
       {GLX_ACCUM_RED_SIZE, GLX_ACCUM_GREEN_SIZE, GLX_ACCUM_BLUE_SIZE, GLX_ACCUM_ALPHA_SIZE}) {
    ASSERT_TRUE(utahgl::glx::attribute(a, attribute, v));
    EXPECT_EQ(v, 16);
  }
  ASSERT_TRUE(utahgl::glx::attribute(a, GLX_CONFIG_CAVEAT, v));
  EXPECT_EQ(v, GLX_SLOW_CONFIG);
}

TEST(GlxChooseVisual, BooleansStandAloneAndSelectExactly) {
  int rgba_double[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
  const FBConfig* c = choose_visual_config(kAll, rgba_double);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->double_buffer);
  EXPECT_EQ(c->depth_size, 0);  // §3.4: no depth asked, none preferred
  int single_depth[] = {GLX_RGBA, GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, 16, None};
  c = choose_visual_config(kAll, single_depth);
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->double_buffer);
  EXPECT_EQ(c->depth_size, 24);
  EXPECT_EQ(c->stencil_size, 0);  // no stencil asked: none preferred
  int stencil[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STENCIL_SIZE, 1, None};
  c = choose_visual_config(kAll, stencil);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->stencil_size, 8);
  EXPECT_EQ(c->accum_size, 0);  // §3.4: no accumulation asked, none preferred
}

TEST(GlxChooseVisual, AccumulationRequestGetsTheLargest) {
  int accum[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_ACCUM_RED_SIZE, 1, GLX_ACCUM_ALPHA_SIZE, 1, None};
  const FBConfig* c = choose_visual_config(kAll, accum);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->id, 8);  // 16 bits; no depth or stencil asked, none preferred
  int too_deep[] = {GLX_RGBA, GLX_ACCUM_BLUE_SIZE, 17, None};
  EXPECT_EQ(choose_visual_config(kAll, too_deep), nullptr);
}

TEST(GlxChooseVisual, ColourIndexStereoDeepStencilAndUnknownChooseNothing) {
  int index[] = {GLX_DOUBLEBUFFER, None};
  EXPECT_EQ(choose_visual_config(kAll, index), nullptr);
  int stereo[] = {GLX_RGBA, GLX_STEREO, None};
  EXPECT_EQ(choose_visual_config(kAll, stereo), nullptr);
  int stencil[] = {GLX_RGBA, GLX_STENCIL_SIZE, 16, None};
  EXPECT_EQ(choose_visual_config(kAll, stencil), nullptr);
  int unknown[] = {GLX_RGBA, 0x7fff, 1, None};
  EXPECT_EQ(choose_visual_config(kAll, unknown), nullptr);
}

// Configurations with and without alpha bitplanes, as make_configs lists them
// on a BGRA visual: 1 and 3 with alpha, 2 and 4 their twins without.
FBConfig with_alpha(int id, bool double_buffer, int depth, int stencil, int alpha) {
  FBConfig c = config(id, double_buffer, depth, stencil);
  c.alpha_size = alpha;
  return c;
}
const std::vector<FBConfig> kAlpha = {with_alpha(1, true, 24, 8, 8), with_alpha(2, true, 24, 8, 0),
                                      with_alpha(3, false, 0, 0, 8), with_alpha(4, false, 0, 0, 0)};

std::vector<int> chosen_alpha_ids(const std::vector<int>& attribs) {
  std::vector<const FBConfig*> out;
  EXPECT_TRUE(choose_configs(kAlpha, attribs.data(), out));
  std::vector<int> ids;
  for (const FBConfig* c : out) ids.push_back(c->id);
  return ids;
}

TEST(GlxConfigs, ConfigsWithoutAlphaHaveNoAlphaBits) {
  int v = -1;
  ASSERT_TRUE(utahgl::glx::attribute(kAlpha[1], GLX_ALPHA_SIZE, v));
  EXPECT_EQ(v, 0);
  ASSERT_TRUE(utahgl::glx::attribute(kAlpha[1], GLX_BUFFER_SIZE, v));
  EXPECT_EQ(v, 24);  // R + G + B
  ASSERT_TRUE(utahgl::glx::attribute(kAlpha[1], GLX_RED_SIZE, v));
  EXPECT_EQ(v, 8);
  ASSERT_TRUE(utahgl::glx::attribute(kAlpha[0], GLX_ALPHA_SIZE, v));
  EXPECT_EQ(v, 8);
  EXPECT_EQ(kAlpha[0].buffer_format(), utahgl::ColorFormat::kBGRA8);
  EXPECT_EQ(kAlpha[1].buffer_format(), utahgl::ColorFormat::kBGRX8);
}

TEST(GlxConfigs, AlphaMinimumAndRule3) {
  // Rule 2 counts requested components only (alpha asked as 0 or not at
  // all is not), so rule 3's smaller GLX_BUFFER_SIZE puts the configurations
  // without alpha first; then rule 4 (single-buffered first).
  EXPECT_EQ(chosen_alpha_ids({None}), (std::vector<int>{4, 2, 3, 1}));
  EXPECT_EQ(chosen_alpha_ids(
                {GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1, GLX_ALPHA_SIZE, 0, None}),
            (std::vector<int>{4, 2, 3, 1}));
  EXPECT_EQ(chosen_alpha_ids(
                {GLX_ALPHA_SIZE, static_cast<int>(GLX_DONT_CARE), GLX_DOUBLEBUFFER, True, None}),
            (std::vector<int>{2, 1}));
  EXPECT_EQ(chosen_alpha_ids({GLX_ALPHA_SIZE, 1, None}), (std::vector<int>{3, 1}));
  EXPECT_EQ(chosen_alpha_ids({GLX_BUFFER_SIZE, 25, None}), (std::vector<int>{3, 1}));
  EXPECT_TRUE(chosen_alpha_ids({GLX_ALPHA_SIZE, 9, None}).empty());
}

TEST(GlxChooseVisual, AlphaOfZeroPrefersNone) {
  // §3.4: a GLX_ALPHA_SIZE of zero (or none given) prefers the smallest
  // alpha buffer, any other the largest.
  int rgba_double[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
  const FBConfig* c = choose_visual_config(kAlpha, rgba_double);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->id, 2);
  int alpha[] = {GLX_RGBA, GLX_ALPHA_SIZE, 1, None};
  c = choose_visual_config(kAlpha, alpha);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->id, 3);
  int zero[] = {GLX_RGBA, GLX_ALPHA_SIZE, 0, None};
  c = choose_visual_config(kAlpha, zero);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->id, 4);
}

}  // namespace

namespace {

// GLX 1.4 §3.3.3: GLX_SAMPLE_BUFFERS and GLX_SAMPLES are minimums sorted
// smaller first after the auxiliary buffers (before depth); more samples than
// offered match nothing. §3.4: glXChooseVisual prefers the fewest samples.
TEST(GlxConfigs, MultisampleMinimumAndSort) {
  std::vector<FBConfig> all = {config(1, true, 24, 8), config(2, true, 0, 0),
                               config(3, true, 24, 8), config(4, true, 0, 0)};
  all[2].samples = all[3].samples = 4;
  const auto ids = [&](const std::vector<int>& attribs) {
    std::vector<const FBConfig*> out;
    EXPECT_TRUE(choose_configs(all, attribs.data(), out));
    std::vector<int> v;
    for (const FBConfig* c : out) v.push_back(c->id);
    return v;
  };
  EXPECT_EQ(ids({None}), (std::vector<int>{1, 2, 3, 4}));  // fewer samples before more depth
  EXPECT_EQ(ids({GLX_SAMPLE_BUFFERS, 1, None}), (std::vector<int>{3, 4}));
  EXPECT_EQ(ids({GLX_SAMPLES, 4, GLX_DEPTH_SIZE, 1, None}), (std::vector<int>{3}));
  EXPECT_TRUE(ids({GLX_SAMPLES, 8, None}).empty());
  int value = -1;
  EXPECT_TRUE(utahgl::glx::attribute(all[2], GLX_SAMPLES, value));
  EXPECT_EQ(value, 4);
  EXPECT_TRUE(utahgl::glx::attribute(all[2], GLX_SAMPLE_BUFFERS, value));
  EXPECT_EQ(value, 1);
  EXPECT_TRUE(utahgl::glx::attribute(all[0], GLX_SAMPLE_BUFFERS, value));
  EXPECT_EQ(value, 0);
  const int plain[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
  const int four[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_SAMPLES_ARB, 4, None};
  const int eight[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_SAMPLES_ARB, 8, None};
  ASSERT_NE(choose_visual_config(all, plain), nullptr);
  EXPECT_EQ(choose_visual_config(all, plain)->samples, 0);
  ASSERT_NE(choose_visual_config(all, four), nullptr);
  EXPECT_EQ(choose_visual_config(all, four)->samples, 4);
  EXPECT_EQ(choose_visual_config(all, eight), nullptr);
}

}  // namespace
