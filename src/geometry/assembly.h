// §2.6.1: primitive assembly. Every mode becomes points, lines or triangles,
// given as vertex indices; quads and polygons are decomposed into triangles.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <span>
#include <vector>

namespace utahgl::geometry {

// 1 for POINTS, 2 for the line modes, 4 for the polygon modes.
int elements_per_primitive(GLenum mode);

// Which diagonal splits the quads of a quad strip (the GL leaves it open): the
// one from their first vertex to their third in winding order, as llvmpipe
// splits QUAD_STRIP, or the other one, as Mesa splits EvalMesh2's FILL strips.
// kPipeline splits quads and quad strips as Mesa's draw pipeline does for a
// draw with an unfilled polygon mode or the polygon stipple: quads (v0 v1 v3,
// v1 v2 v3), quad strips (v2 v0 v3, v0 v1 v3). Clipping never changes the
// split (geometry/pipeline.cpp).
enum class QuadDiagonal { kFirstThird, kSecondFourth, kPipeline };

// §3.5.4: which edges of the assembled triangles are boundary edges, for the
// POINT and LINE polygon modes: one byte per triangle, bit k for the edge from
// its corner k to corner k + 1 (mod 3). Diagonals that split quads and polygons
// never are; an edge of a separate triangle, a quad or a polygon is when its
// first vertex's edge flag is TRUE (§2.6.2); strips and fans ignore the flags.
// Bit 3 marks the first triangle of each polygon (§3.5: each triangle of a
// strip, fan or series; each quad; the polygon of POLYGON).
inline constexpr uint8_t kStartsPolygon = 8;

struct EdgeOutput {
  std::span<const uint8_t> flags;  // the vertices' edge flags; empty: all TRUE
  std::vector<uint8_t>& edges;
};

// Replaces `elements` with the indices of the complete primitives among `count`
// vertices of `mode`, elements_per_primitive(mode) per primitive; incomplete
// ones are dropped. A point is its vertex; a line is its two ends, the second
// provoking (§2.14.7, table 2.12); a triangle is its three corners, keeping the
// winding of the primitive it came from, then its provoking vertex. Polygons
// are fans whose triangles start at their second corner (v_i, v_i+1, v_0), as
// in Mesa, so clipped and unfilled polygons match it. Fills `edge_output` too
// when given.
void assemble(GLenum mode, uint32_t count, std::vector<uint32_t>& elements,
              QuadDiagonal diagonal = QuadDiagonal::kFirstThird,
              const EdgeOutput* edge_output = nullptr);

}  // namespace utahgl::geometry
