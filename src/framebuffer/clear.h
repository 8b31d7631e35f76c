// §4.2.3 glClear of the colour and depth buffers.
#pragma once

#include <GL/gl.h>

namespace utahgl {

struct Context;

// Clears the buffers mask names that ctx.draw_framebuffer has, through the
// colour and depth writemasks. Stencil and accumulation bits are ignored:
// there are no such buffers.
void clear(Context& ctx, GLbitfield mask);

}  // namespace utahgl
