// §2.6.1: primitive assembly. Every mode becomes points, lines or triangles,
// given as vertex indices; quads and polygons are decomposed into triangles.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace utahgl::geometry {

// 1 for POINTS, 2 for the line modes, 3 for the polygon modes.
int vertices_per_primitive(GLenum mode);

// Replaces `elements` with the indices of the complete primitives among `count`
// vertices of `mode`, vertices_per_primitive(mode) per primitive; incomplete
// ones are dropped. The last index of each is its provoking vertex (§2.14.7,
// table 2.12), and every triangle keeps the winding of the primitive it came from.
void assemble(GLenum mode, uint32_t count, std::vector<uint32_t>& elements);

}  // namespace utahgl::geometry
