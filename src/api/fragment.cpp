// §4.1.5 depth test, §4.2 whole-framebuffer operations: masks and clears.
#include "api/entry.h"
#include "framebuffer/clear.h"

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glDepthFunc(GLenum func) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, func < GL_NEVER || func > GL_ALWAYS, GL_INVALID_ENUM)) return;
  ctx->depth.depth_func = func;
}

UTAHGL_EXPORT void APIENTRY glDepthMask(GLboolean flag) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  ctx->depth.depth_writemask = flag != GL_FALSE;
}

UTAHGL_EXPORT void APIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  ctx->color_buffer.color_writemask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
}

UTAHGL_EXPORT void APIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  ctx->color_buffer.color_clear_value = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
}

UTAHGL_EXPORT void APIENTRY glClearDepth(GLclampd depth) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  ctx->depth.depth_clear_value = clamp01(depth);
}

// §4.2.3: unknown bits are INVALID_VALUE; absent buffers are left alone.
UTAHGL_EXPORT void APIENTRY glClear(GLbitfield mask) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  constexpr GLbitfield kKnown =
      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (reject(*ctx, (mask & ~kKnown) != 0, GL_INVALID_VALUE)) return;
  if (ctx->draw_framebuffer) clear(*ctx, mask);
}
