#include "geometry/assembly.h"

namespace utahgl::geometry {
namespace {

using Elements = std::vector<uint32_t>;

// Bits of FanEdges-style boundary masks: the edge from corner k to k + 1.
constexpr uint8_t kE0 = 1, kE1 = 2, kE2 = 4, kAllEdges = kE0 | kE1 | kE2;
constexpr uint8_t kFirst = kStartsPolygon;

struct Sink {
  Elements& e;
  const EdgeOutput* edges;

  void point(uint32_t a) { e.push_back(a); }
  void line(uint32_t a, uint32_t b) { e.insert(e.end(), {a, b}); }
  // A triangle: its three corners, then the vertex that provokes its flat
  // colour; `boundary` has its edges that are edges of the primitive, which
  // take their first vertex's edge flag when `flagged`.
  void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t provoking, uint8_t boundary,
                bool flagged = true) {
    e.insert(e.end(), {a, b, c, provoking});
    if (!edges) return;
    if (flagged && !edges->flags.empty()) {
      const uint32_t corner[3] = {a, b, c};
      for (int k = 0; k < 3; ++k)
        if (!edges->flags[corner[k]]) boundary &= static_cast<uint8_t>(~(1u << k));
    }
    edges->edges.push_back(boundary);
  }
};

void points(uint32_t n, Sink& s) {
  for (uint32_t i = 0; i < n; ++i) s.point(i);
}

void lines(uint32_t n, Sink& s) {
  for (uint32_t i = 0; i + 1 < n; i += 2) s.line(i, i + 1);
}

void line_strip(uint32_t n, Sink& s) {
  for (uint32_t i = 0; i + 1 < n; ++i) s.line(i, i + 1);
}

// The closing segment ends at the first vertex, its provoking one (table 2.12).
void line_loop(uint32_t n, Sink& s) {
  if (n < 2) return;
  line_strip(n, s);
  s.line(n - 1, 0);
}

void triangles(uint32_t n, Sink& s) {
  for (uint32_t i = 0; i + 2 < n; i += 3) s.triangle(i, i + 1, i + 2, i + 2, kAllEdges | kFirst);
}

// Odd triangles swap their first two vertices so all keep one winding.
void triangle_strip(uint32_t n, Sink& s) {
  for (uint32_t i = 0; i + 2 < n; ++i) {
    const uint32_t odd = i & 1u;
    s.triangle(i + odd, i + 1 - odd, i + 2, i + 2, kAllEdges | kFirst, false);
  }
}

void triangle_fan(uint32_t n, Sink& s) {
  for (uint32_t i = 1; i + 1 < n; ++i) s.triangle(0, i, i + 1, i + 1, kAllEdges | kFirst, false);
}

// Split along the diagonal from the first to the third vertex, as llvmpipe
// does, so smooth-shaded quads interpolate the same way (or as its draw
// pipeline does); v3 provokes both.
void quads(uint32_t n, Sink& s, QuadDiagonal diagonal) {
  for (uint32_t i = 0; i + 3 < n; i += 4) {
    if (diagonal == QuadDiagonal::kPipeline) {
      s.triangle(i, i + 1, i + 3, i + 3, kE0 | kE2 | kFirst);
      s.triangle(i + 1, i + 2, i + 3, i + 3, kE0 | kE1);
    } else {
      s.triangle(i, i + 1, i + 2, i + 3, kE0 | kE1 | kFirst);
      s.triangle(i, i + 2, i + 3, i + 3, kE1 | kE2);
    }
  }
}

// Quad i is v2i, v2i+1, v2i+3, v2i+2 in winding order, split along `diagonal`;
// v2i+3 provokes both halves. Its four sides are its boundary edges.
void quad_strip(uint32_t n, Sink& s, QuadDiagonal diagonal) {
  for (uint32_t i = 0; i + 3 < n; i += 2) {
    if (diagonal == QuadDiagonal::kFirstThird) {
      s.triangle(i, i + 1, i + 3, i + 3, kE0 | kE1 | kFirst, false);
      s.triangle(i, i + 3, i + 2, i + 3, kE1 | kE2, false);
    } else if (diagonal == QuadDiagonal::kPipeline) {
      s.triangle(i + 2, i, i + 3, i + 3, kE0 | kE2 | kFirst, false);
      s.triangle(i, i + 1, i + 3, i + 3, kE0 | kE1, false);
    } else {
      s.triangle(i, i + 1, i + 2, i + 3, kE0 | kE2 | kFirst, false);
      s.triangle(i + 1, i + 3, i + 2, i + 3, kE0 | kE1, false);
    }
  }
}

// A fan around v0, the provoking vertex, each triangle v_i, v_i+1, v_0.
void polygon(uint32_t n, Sink& s) {
  for (uint32_t i = 1; i + 1 < n; ++i) {
    uint8_t boundary = kE0;
    if (i == 1) boundary |= kE2 | kFirst;
    if (i + 2 == n) boundary |= kE1;
    s.triangle(i, i + 1, 0, 0, boundary);
  }
}

}  // namespace

int elements_per_primitive(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return 1;
    case GL_LINES:
    case GL_LINE_STRIP:
    case GL_LINE_LOOP: return 2;
    default: return 4;
  }
}

void assemble(GLenum mode, uint32_t count, std::vector<uint32_t>& elements, QuadDiagonal diagonal,
              const EdgeOutput* edge_output) {
  elements.clear();
  if (edge_output) edge_output->edges.clear();
  Sink s{elements, edge_output};
  switch (mode) {
    case GL_POINTS: points(count, s); break;
    case GL_LINES: lines(count, s); break;
    case GL_LINE_STRIP: line_strip(count, s); break;
    case GL_LINE_LOOP: line_loop(count, s); break;
    case GL_TRIANGLES: triangles(count, s); break;
    case GL_TRIANGLE_STRIP: triangle_strip(count, s); break;
    case GL_TRIANGLE_FAN: triangle_fan(count, s); break;
    case GL_QUADS: quads(count, s, diagonal); break;
    case GL_QUAD_STRIP: quad_strip(count, s, diagonal); break;
    case GL_POLYGON: polygon(count, s); break;
    default: break;
  }
}

}  // namespace utahgl::geometry
