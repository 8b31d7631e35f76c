// §4.1.2 scissor, §4.1.4 alpha test, §4.1.5 stencil test, §4.1.6 depth test,
// §4.1.7 blending, §4.1.10 logic op, §4.2 whole-framebuffer operations: masks
// and clears.
#include "api/lists.h"
#include "framebuffer/clear.h"

namespace utahgl::api {

namespace {

bool is_comparison(GLenum func) { return func >= GL_NEVER && func <= GL_ALWAYS; }

// §4.1.5 and GL 1.4's wrapping increment and decrement.
bool is_stencil_op(GLenum op) {
  switch (op) {
    case GL_KEEP:
    case GL_ZERO:
    case GL_REPLACE:
    case GL_INCR:
    case GL_DECR:
    case GL_INVERT:
    case GL_INCR_WRAP:
    case GL_DECR_WRAP: return true;
    default: return false;
  }
}

// §4.1.7, table 4.1 (1.4 takes SRC_COLOR and ONE_MINUS_SRC_COLOR as source
// factors and DST_COLOR, ONE_MINUS_DST_COLOR as destination ones);
// SRC_ALPHA_SATURATE is a source factor only.
bool is_blend_factor(GLenum f, bool source) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA: return true;
    case GL_SRC_ALPHA_SATURATE: return source;
    default: return false;
  }
}

bool is_blend_equation(GLenum mode) {
  switch (mode) {
    case GL_FUNC_ADD:
    case GL_FUNC_SUBTRACT:
    case GL_FUNC_REVERSE_SUBTRACT:
    case GL_MIN:
    case GL_MAX: return true;
    default: return false;
  }
}

}  // namespace

// §4.1.2
void exec_scissor(Context& ctx, GLint x, GLint y, GLsizei width, GLsizei height) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, width < 0 || height < 0, GL_INVALID_VALUE)) return;
  ctx.scissor.scissor_box = {x, y, width, height};
}

// §4.1.4: the reference is clamped to [0, 1] when given.
void exec_alpha_func(Context& ctx, GLenum func, float ref) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !is_comparison(func), GL_INVALID_ENUM)) return;
  ctx.color_buffer.alpha_test_func = func;
  ctx.color_buffer.alpha_test_ref = clamp01(ref);
}

// §4.1.7: BlendFunc sets the RGB and alpha factors alike.
void exec_blend_func_separate(Context& ctx, GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha,
                              GLenum dst_alpha) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const bool known = is_blend_factor(src_rgb, true) && is_blend_factor(dst_rgb, false) &&
                     is_blend_factor(src_alpha, true) && is_blend_factor(dst_alpha, false);
  if (reject(ctx, !known, GL_INVALID_ENUM)) return;
  ColorBufferState& c = ctx.color_buffer;
  c.blend_src_rgb = src_rgb;
  c.blend_dst_rgb = dst_rgb;
  c.blend_src_alpha = src_alpha;
  c.blend_dst_alpha = dst_alpha;
}

void exec_blend_equation(Context& ctx, GLenum mode) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !is_blend_equation(mode), GL_INVALID_ENUM)) return;
  ctx.color_buffer.blend_equation = mode;
}

// §4.1.7: the constant colour is clamped to [0, 1] when given.
void exec_blend_color(Context& ctx, float r, float g, float b, float a) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.color_buffer.blend_color = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
}

// §4.1.10, table 4.2: the sixteen ops are CLEAR through SET.
void exec_logic_op(Context& ctx, GLenum opcode) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, opcode < GL_CLEAR || opcode > GL_SET, GL_INVALID_ENUM)) return;
  ctx.color_buffer.logic_op_mode = opcode;
}

void exec_stencil_func(Context& ctx, GLenum func, GLint ref, GLuint mask) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !is_comparison(func), GL_INVALID_ENUM)) return;
  ctx.stencil.stencil_func = func;
  ctx.stencil.stencil_ref = ref;
  ctx.stencil.stencil_value_mask = mask;
}

void exec_stencil_op(Context& ctx, GLenum sfail, GLenum dpfail, GLenum dppass) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const bool known = is_stencil_op(sfail) && is_stencil_op(dpfail) && is_stencil_op(dppass);
  if (reject(ctx, !known, GL_INVALID_ENUM)) return;
  ctx.stencil.stencil_fail = sfail;
  ctx.stencil.stencil_pass_depth_fail = dpfail;
  ctx.stencil.stencil_pass_depth_pass = dppass;
}

// §4.2.2
void exec_stencil_mask(Context& ctx, GLuint mask) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.stencil.stencil_writemask = mask;
}

// §4.2.3: kept as given, masked to the buffer's bits when clearing.
void exec_clear_stencil(Context& ctx, GLint s) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.stencil.stencil_clear_value = s;
}

void exec_depth_func(Context& ctx, GLenum func) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !is_comparison(func), GL_INVALID_ENUM)) return;
  ctx.depth.depth_func = func;
}

void exec_depth_mask(Context& ctx, GLboolean flag) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.depth.depth_writemask = flag != GL_FALSE;
}

void exec_color_mask(Context& ctx, GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.color_buffer.color_writemask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
}

void exec_clear_color(Context& ctx, float r, float g, float b, float a) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.color_buffer.color_clear_value = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
}

// §4.2.2: in RGBA mode there is no index buffer to mask; the mask is kept
// whole for the query and the attribute stack.
void exec_index_mask(Context& ctx, GLuint mask) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.color_buffer.index_writemask = mask;
}

// §4.2.3: an index of unspecified fixed-point precision; with no index
// bits to mask it to, kept as given.
void exec_clear_index(Context& ctx, float index) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.color_buffer.index_clear_value = index;
}

void exec_clear_depth(Context& ctx, double depth) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.depth.depth_clear_value = clamp01(depth);
}

// §4.2.3: unknown bits are INVALID_VALUE; absent buffers are left alone.
void exec_clear(Context& ctx, GLbitfield mask) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  constexpr GLbitfield kKnown =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (reject(ctx, (mask & ~kKnown) != 0, GL_INVALID_VALUE)) return;
  if (ctx.draw_framebuffer) clear(ctx, mask);
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  UTAHGL_LISTED(stencil_func, func, ref, mask);
}

UTAHGL_EXPORT void APIENTRY glStencilOp(GLenum sfail, GLenum dpfail, GLenum dppass) {
  UTAHGL_LISTED(stencil_op, sfail, dpfail, dppass);
}

UTAHGL_EXPORT void APIENTRY glStencilMask(GLuint mask) { UTAHGL_LISTED(stencil_mask, mask); }
UTAHGL_EXPORT void APIENTRY glClearStencil(GLint s) { UTAHGL_LISTED(clear_stencil, s); }
UTAHGL_EXPORT void APIENTRY glDepthFunc(GLenum func) { UTAHGL_LISTED(depth_func, func); }
UTAHGL_EXPORT void APIENTRY glDepthMask(GLboolean flag) { UTAHGL_LISTED(depth_mask, flag); }

UTAHGL_EXPORT void APIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  UTAHGL_LISTED(color_mask, r, g, b, a);
}

UTAHGL_EXPORT void APIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  UTAHGL_LISTED(clear_color, r, g, b, a);
}

UTAHGL_EXPORT void APIENTRY glClearDepth(GLclampd depth) { UTAHGL_LISTED(clear_depth, depth); }
UTAHGL_EXPORT void APIENTRY glClearIndex(GLfloat c) { UTAHGL_LISTED(clear_index, c); }
UTAHGL_EXPORT void APIENTRY glIndexMask(GLuint mask) { UTAHGL_LISTED(index_mask, mask); }
UTAHGL_EXPORT void APIENTRY glClear(GLbitfield mask) { UTAHGL_LISTED(clear, mask); }

UTAHGL_EXPORT void APIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  UTAHGL_LISTED(scissor, x, y, width, height);
}

UTAHGL_EXPORT void APIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  UTAHGL_LISTED(alpha_func, func, ref);
}

UTAHGL_EXPORT void APIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  UTAHGL_LISTED(blend_func_separate, sfactor, dfactor, sfactor, dfactor);
}

UTAHGL_EXPORT void APIENTRY glBlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha,
                                                GLenum dst_alpha) {
  UTAHGL_LISTED(blend_func_separate, src_rgb, dst_rgb, src_alpha, dst_alpha);
}

UTAHGL_EXPORT void APIENTRY glBlendEquation(GLenum mode) { UTAHGL_LISTED(blend_equation, mode); }

UTAHGL_EXPORT void APIENTRY glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  UTAHGL_LISTED(blend_color, r, g, b, a);
}

UTAHGL_EXPORT void APIENTRY glLogicOp(GLenum opcode) { UTAHGL_LISTED(logic_op, opcode); }
