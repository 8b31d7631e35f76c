#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "fragment/textured.h"
#include "framebuffer/draw_buffer.h"
#include "framebuffer/framebuffer.h"
#include "framebuffer/multisample.h"
#include "framebuffer/pixel_format.h"
#include "raster/draw_state.h"
#include "raster/multisample.h"
#include "state/context.h"

namespace utahgl::raster {
namespace {

// A rectangle x, y, width, height (viewport, scissor box) within the framebuffer.
PixelRect within(const std::array<GLint, 4>& r, const Framebuffer& fb) {
  const int64_t x1 = int64_t{r[0]} + r[2], y1 = int64_t{r[1]} + r[3];
  return {std::max(r[0], 0), std::max(r[1], 0), static_cast<int>(std::min<int64_t>(x1, fb.width)),
          static_cast<int>(std::min<int64_t>(y1, fb.height))};
}

// §4.1.1: fragments outside the framebuffer belong to no one; §4.1.2: the
// scissor test discards those outside the box, so it bounds them too.
PixelRect window_bounds(const Context& ctx, const Framebuffer& fb) {
  const PixelRect all{0, 0, fb.width, fb.height};
  return ctx.scissor.scissor_test ? within(ctx.scissor.scissor_box, fb) : all;
}

void set_depth(const Context& ctx, Framebuffer& fb, fragment::Target* t, fragment::PathKey* key) {
  const size_t pixels = static_cast<size_t>(fb.width) * static_cast<size_t>(fb.height);
  if (!fb.has_depth() || fb.depth.data.size() < pixels) return;
  t->depth = fb.depth.data.data();
  t->depth_scale = static_cast<float>(fb.depth.max_value());
  key->depth_test = ctx.depth.depth_test;
  key->depth_func = ctx.depth.depth_func;
  key->depth_write = ctx.depth.depth_writemask;
  // The run-time paths (stencil, general) read the depth test from here.
  t->stencil.depth_func = key->depth_test ? key->depth_func : 0;
  t->stencil.depth_write = key->depth_test && key->depth_write;
}

// §4.1.5: the stencil paths run only while the test is enabled and a stencil
// buffer exists; without one the test passes, the paths without it apply.
void set_stencil(const Context& ctx, Framebuffer& fb, fragment::Target* t, fragment::PathKey* key) {
  const size_t pixels = static_cast<size_t>(fb.width) * static_cast<size_t>(fb.height);
  const StencilState& s = ctx.stencil;
  if (!s.stencil_test || !fb.has_stencil() || fb.stencil.data.size() < pixels) return;
  fragment::StencilTest& st = t->stencil;
  st.buffer = fb.stencil.data.data();
  st.max = fb.stencil.max_value();
  st.func = s.stencil_func;
  st.ref = static_cast<uint32_t>(std::clamp<GLint>(s.stencil_ref, 0, static_cast<GLint>(st.max)));
  st.value_mask = s.stencil_value_mask & st.max;
  st.writemask = s.stencil_writemask & st.max;
  st.sfail = s.stencil_fail;
  st.dpfail = s.stencil_pass_depth_fail;
  st.dppass = s.stencil_pass_depth_pass;
  key->stencil_test = true;
}

// §3.5.5: r is 2 / (2^n - 1) for an n-bit depth buffer, Mesa's value (twice
// its minimum resolvable difference); without a depth buffer, as for 24 bits.
// §3.5.6: the stipple applies while enabled.
void set_polygon(const Context& ctx, const Framebuffer& fb, DrawState* ds) {
  const PolygonState& p = ctx.polygon;
  const int bits = fb.has_depth() ? fb.depth.bits : 24;
  const double r = 2.0 / (static_cast<double>(uint64_t{1} << bits) - 1.0);
  ds->offset_factor = p.polygon_offset_factor;
  ds->offset_units = static_cast<float>(p.polygon_offset_units * r);
  ds->offset_point = p.polygon_offset_point;
  ds->offset_line = p.polygon_offset_line;
  ds->offset_fill = p.polygon_offset_fill;
  if (p.polygon_stipple) ds->stipple = ctx.polygon_stipple.pattern.data();
}

// The operations of the general path; it is chosen when one of them is on.
void set_general_ops(const Context& ctx, fragment::Target* t, fragment::PathKey* key) {
  fragment::GeneralOps& o = t->ops;
  const ColorBufferState& c = ctx.color_buffer;
  const FogState& f = ctx.fog;
  o.color_sum = key->color_sum;
  o.fog = f.fog;
  o.fog_mode = f.fog_mode;
  o.fog_density = f.fog_density;
  o.fog_start = f.fog_start;
  o.fog_end = f.fog_end;
  o.fog_color = {f.fog_color.r, f.fog_color.g, f.fog_color.b};
  o.alpha_test = c.alpha_test;
  o.alpha_func = c.alpha_test_func;
  o.alpha_ref = c.alpha_test_ref;
  // §4.1.10: the logic op overrides blending.
  o.logic_op = c.color_logic_op;
  o.logic_op_mode = c.logic_op_mode;
  o.blend = c.blend && !c.color_logic_op;
  o.blend_src_rgb = c.blend_src_rgb;
  o.blend_dst_rgb = c.blend_dst_rgb;
  o.blend_src_alpha = c.blend_src_alpha;
  o.blend_dst_alpha = c.blend_dst_alpha;
  o.blend_equation = c.blend_equation;
  o.blend_color = {c.blend_color.r, c.blend_color.g, c.blend_color.b, c.blend_color.a};
  key->general = o.fog || o.alpha_test || o.logic_op || o.blend;
}

// §4.1.3: a sample plane's alpha to coverage and alpha to one, while MULTISAMPLE is on.
void set_sample_ops(const Context& ctx, int sample, fragment::Target* t, fragment::PathKey* key) {
  const MultisampleState& m = ctx.multisample;
  if (!m.multisample) return;
  fragment::GeneralOps& o = t->ops;
  o.alpha_to_coverage = m.sample_alpha_to_coverage;
  o.coverage_ref = static_cast<float>(sample) / kMultisampleSamples;
  o.alpha_to_one = m.sample_alpha_to_one;
  o.sample_alpha = o.alpha_to_coverage || o.alpha_to_one;
  key->general = key->general || o.sample_alpha;
}

// §3.8.15: the unit's enabled target of highest precedence (CUBE_MAP, 3D,
// 2D, 1D), or -1 when texturing is disabled on it.
int enabled_target(const TextureUnit& unit) {
  for (int t = kTextureTargetCount - 1; t >= 0; --t)
    if (unit.enabled[t]) return t;
  return -1;
}

// §3.8.10, §3.8.15: the units that texture, each with its enabled target's
// bound object, which must be complete (an incomplete one disables the
// unit). Texturing applies in RGBA mode, the only mode here.
void set_texture_ops(const Context& ctx, DrawState* ds) {
  fragment::TextureOps& ops = ds->texture;
  ops.count = 0;
  ops.framebuffer_height =
      ds->framebuffer_height;  // LOD quads pair rows as llvmpipe's top-down frame
  ds->texture_units = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = ctx.texture.units[u];
    const int target = enabled_target(unit);
    if (target < 0) continue;
    const TextureObject* object = unit.bound[target].get();
    if (object == nullptr || !texture_complete(*object)) continue;
    ops.units[ops.count++] = {u, static_cast<TextureTarget>(target), object, &unit.env};
    ds->texture_units |= 1u << u;
  }
  fragment::make_samplers(&ops);
}

// §3.4.2: aliased widths are rounded, halves up as llvmpipe's util_iround, and
// the result is at least 1; the width is first clamped to the supported range.
int line_width(const LineState& l) {
  return static_cast<int>(std::lround(std::clamp(l.line_width, kMinLineWidth, kMaxLineWidth)));
}

// §3.4.2: the smooth width clamped to SMOOTH_LINE_WIDTH_RANGE (NaN as 1).
float smooth_line_width(const LineState& l) {
  return l.line_width >= kMinLineWidth ? std::min(l.line_width, kMaxLineWidth) : kMinLineWidth;
}

DrawState build(Context& ctx) {
  DrawState ds;
  ds.line_width = line_width(ctx.line);
  ds.point_smooth = ctx.point.point_smooth;
  ds.line_smooth = ctx.line.line_smooth;
  ds.smooth_line_width = smooth_line_width(ctx.line);
  ds.line_stipple.enabled = ctx.line.line_stipple;
  ds.line_stipple.pattern = ctx.line.line_stipple_pattern;
  ds.line_stipple.factor = ctx.line.line_stipple_repeat;
  ds.subpixel_shift_x = ctx.debug_subpixel_shift_x;
  ds.subpixel_shift_y = ctx.debug_subpixel_shift_y;
  Framebuffer* fb = ctx.draw_framebuffer;
  if (fb == nullptr || fb->color.origin == nullptr || fb->width <= 0 || fb->height <= 0) {
    return ds;  // empty bounds: every primitive is dropped
  }
  const DrawColors colors = draw_colors(ctx, *fb);
  ds.window_bounds = window_bounds(ctx, *fb);
  ds.bounds = intersect(within(ctx.transform.viewport, *fb), ds.window_bounds);
  ds.framebuffer_height = fb->height;

  fragment::Target& t = ds.target;
  t.width = fb->width;
  t.color = colors.first->origin;
  t.second_color = colors.second ? colors.second->origin : nullptr;
  t.color_stride = fb->color.row_stride;
  t.color_mask = channel_byte_mask(fb->color.format, color_write_channels(ctx));
  fragment::PathKey key;
  key.format = fb->color.format;
  key.color_write = t.color_mask != 0;
  // §3.9: lighting always sums, but only SEPARATE_SPECULAR_COLOR makes a
  // secondary colour other than 0; without lighting COLOR_SUM decides.
  const LightingState& l = ctx.lighting;
  key.color_sum =
      l.lighting ? l.light_model_color_control == GL_SEPARATE_SPECULAR_COLOR : l.color_sum;
  // §4.1.6: samples are counted only while an occlusion query is active.
  if (ctx.queries.current != 0) t.samples_passed = &ctx.queries.samples_passed;
  set_depth(ctx, *fb, &t, &key);
  set_stencil(ctx, *fb, &t, &key);
  set_polygon(ctx, *fb, &ds);
  set_general_ops(ctx, &t, &key);
  if (fb->sample_index >= 0) set_sample_ops(ctx, fb->sample_index, &t, &key);
  set_texture_ops(ctx, &ds);
  // Two buffers or texturing: the general path (the specialised paths know
  // nothing of textures).
  key.general = key.general || t.second_color != nullptr || ds.texture.count > 0;
  ds.color_sum = key.color_sum;
  ds.shade = fragment::select_path(key);
  ds.shade_general = fragment::general_path(key.format);
  if (ds.texture.count > 0) {
    const fragment::BlockFn textured = fragment::textured_path(key.format, t, ds.texture);
    if (textured != nullptr) ds.shade = textured;
  }
  return ds;
}

}  // namespace

// Rebuilt on every call: it is a handful of loads and one table lookup,
// cheaper than tracking which of the dirty bits geometry/ also consumes.
// A multisampled draw framebuffer first prepares its sample planes (each
// through this function: they are single-sample framebuffers).
const DrawState& prepare(Context& ctx) {
  const MultisampleDraw* samples = prepare_samples(ctx);
  thread_local DrawState ds;
  ds = build(ctx);
  // The copy's own TextureOps, which live as long as ds.
  ds.target.ops.texture = ds.texture.count > 0 ? &ds.texture : nullptr;
  ds.multisample = samples;
  return ds;
}

}  // namespace utahgl::raster
