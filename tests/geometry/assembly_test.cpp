// §2.6.1 primitive assembly; the provoking vertex (table 2.12) comes last.
#include <gtest/gtest.h>

#include "geometry/assembly.h"

namespace utahgl::geometry {
namespace {

using E = std::vector<uint32_t>;

E assembled(GLenum mode, uint32_t count) {
  E e;
  assemble(mode, count, e);
  return e;
}

TEST(Assembly, Points) {
  EXPECT_EQ(assembled(GL_POINTS, 3), (E{0, 1, 2}));
  EXPECT_EQ(elements_per_primitive(GL_POINTS), 1);
}

TEST(Assembly, Lines) {
  EXPECT_EQ(assembled(GL_LINES, 5), (E{0, 1, 2, 3}));  // the odd vertex is dropped
  EXPECT_EQ(assembled(GL_LINES, 1), E{});
  EXPECT_EQ(elements_per_primitive(GL_LINES), 2);
}

TEST(Assembly, LineStrip) {
  EXPECT_EQ(assembled(GL_LINE_STRIP, 4), (E{0, 1, 1, 2, 2, 3}));
  EXPECT_EQ(assembled(GL_LINE_STRIP, 1), E{});
  EXPECT_EQ(elements_per_primitive(GL_LINE_STRIP), 2);
}

TEST(Assembly, LineLoopClosesOnTheFirstVertex) {
  EXPECT_EQ(assembled(GL_LINE_LOOP, 3), (E{0, 1, 1, 2, 2, 0}));
  EXPECT_EQ(assembled(GL_LINE_LOOP, 2), (E{0, 1, 1, 0}));
  EXPECT_EQ(assembled(GL_LINE_LOOP, 1), E{});
  EXPECT_EQ(elements_per_primitive(GL_LINE_LOOP), 2);
}

TEST(Assembly, Triangles) {
  EXPECT_EQ(assembled(GL_TRIANGLES, 8), (E{0, 1, 2, 2, 3, 4, 5, 5}));
  EXPECT_EQ(assembled(GL_TRIANGLES, 2), E{});
  EXPECT_EQ(elements_per_primitive(GL_TRIANGLES), 4);
}

TEST(Assembly, TriangleStripKeepsWindingAndProvokesWithILast) {
  EXPECT_EQ(assembled(GL_TRIANGLE_STRIP, 5), (E{0, 1, 2, 2, 2, 1, 3, 3, 2, 3, 4, 4}));
  EXPECT_EQ(assembled(GL_TRIANGLE_STRIP, 2), E{});
}

TEST(Assembly, TriangleFan) {
  EXPECT_EQ(assembled(GL_TRIANGLE_FAN, 5), (E{0, 1, 2, 2, 0, 2, 3, 3, 0, 3, 4, 4}));
  EXPECT_EQ(assembled(GL_TRIANGLE_FAN, 2), E{});
}

TEST(Assembly, QuadsProvokeWithTheFourthVertex) {
  EXPECT_EQ(assembled(GL_QUADS, 11), (E{0, 1, 2, 3, 0, 2, 3, 3, 4, 5, 6, 7, 4, 6, 7, 7}));
  EXPECT_EQ(assembled(GL_QUADS, 3), E{});
  EXPECT_EQ(elements_per_primitive(GL_QUADS), 4);
}

TEST(Assembly, QuadStripProvokesWithTheLastOfEachQuad) {
  EXPECT_EQ(assembled(GL_QUAD_STRIP, 7), (E{0, 1, 3, 3, 0, 3, 2, 3, 2, 3, 5, 5, 2, 5, 4, 5}));
  EXPECT_EQ(assembled(GL_QUAD_STRIP, 3), E{});
}

// The other diagonal (EvalMesh2 FILL): v2i+1 to v2i+2, the same winding and
// provoking vertex.
TEST(Assembly, QuadStripSplitAlongTheSecondDiagonal) {
  E e;
  assemble(GL_QUAD_STRIP, 6, e, QuadDiagonal::kSecondFourth);
  EXPECT_EQ(e, (E{0, 1, 2, 3, 1, 3, 2, 3, 2, 3, 4, 5, 3, 5, 4, 5}));
}

TEST(Assembly, PolygonProvokesWithTheFirstVertex) {
  EXPECT_EQ(assembled(GL_POLYGON, 5), (E{1, 2, 0, 0, 2, 3, 0, 0, 3, 4, 0, 0}));
  EXPECT_EQ(assembled(GL_POLYGON, 2), E{});
  EXPECT_EQ(elements_per_primitive(GL_POLYGON), 4);
}

// §3.5.4: boundary edges per triangle, bit k for corner k to corner k + 1.
std::vector<uint8_t> edges(GLenum mode, std::vector<uint8_t> flags,
                           QuadDiagonal diagonal = QuadDiagonal::kFirstThird) {
  E e;
  std::vector<uint8_t> out;
  const EdgeOutput o{flags, out};
  assemble(mode, static_cast<uint32_t>(flags.size()), e, diagonal, &o);
  EXPECT_EQ(out.size(), e.size() / 4);
  return out;
}

// Bit 3 (kStartsPolygon) marks the first triangle of each polygon (§3.5).
TEST(Assembly, EdgeFlagsMarkTheStartOfBoundaryEdges) {
  // The second vertex's edge (v1 -> v2) is hidden.
  EXPECT_EQ(edges(GL_TRIANGLES, {1, 0, 1, 1, 1, 1}), (std::vector<uint8_t>{0b1101, 0b1111}));
  // Quads: the diagonal is never a boundary; v1 -> v2 hidden.
  EXPECT_EQ(edges(GL_QUADS, {1, 0, 1, 1}), (std::vector<uint8_t>{0b1001, 0b110}));
  EXPECT_EQ(edges(GL_QUADS, {1, 0, 1, 1}, QuadDiagonal::kPipeline),
            (std::vector<uint8_t>{0b1101, 0b010}));
  // A pentagon (v1 v2 v0), (v2 v3 v0), (v3 v4 v0): v3 -> v4 hidden.
  EXPECT_EQ(edges(GL_POLYGON, {1, 1, 1, 0, 1}), (std::vector<uint8_t>{0b1101, 0b001, 0b010}));
}

TEST(Assembly, StripsAndFansIgnoreEdgeFlags) {
  EXPECT_EQ(edges(GL_TRIANGLE_STRIP, {0, 0, 0, 0}), (std::vector<uint8_t>{0b1111, 0b1111}));
  EXPECT_EQ(edges(GL_TRIANGLE_FAN, {0, 0, 0, 0}), (std::vector<uint8_t>{0b1111, 0b1111}));
  // A quad strip's quads show their four sides, not the diagonal.
  EXPECT_EQ(edges(GL_QUAD_STRIP, {0, 0, 0, 0, 0, 0}),
            (std::vector<uint8_t>{0b1011, 0b110, 0b1011, 0b110}));
}

TEST(Assembly, QuadsSplitAsMesasPipeline) {
  E e;
  assemble(GL_QUADS, 4, e, QuadDiagonal::kPipeline);
  EXPECT_EQ(e, (E{0, 1, 3, 3, 1, 2, 3, 3}));
  assemble(GL_QUAD_STRIP, 4, e, QuadDiagonal::kPipeline);
  EXPECT_EQ(e, (E{2, 0, 3, 3, 0, 1, 3, 3}));
}

TEST(Assembly, ReplacesPreviousContents) {
  E e{7, 7, 7};
  assemble(GL_POINTS, 1, e);
  EXPECT_EQ(e, E{0});
}

}  // namespace
}  // namespace utahgl::geometry
