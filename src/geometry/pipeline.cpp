#include "geometry/pipeline.h"

#include <algorithm>

#include "geometry/assembly.h"
#include "geometry/point_size.h"
#include "geometry/primitives.h"
#include "geometry/render_mode.h"
#include "geometry/vertices.h"
#include "raster/raster.h"
#include "state/context.h"

namespace utahgl::geometry {
namespace {

void draw_points(const raster::DrawState& ds, const PointSizer& size, const VertexBatch& batch,
                 const Workspace& ws) {
  raster::Vertex p;
  for (uint32_t v : ws.elements) {
    if (!process_point(ws, v, p)) continue;
    p.point_size = size(batch.position[v]);
    raster::point(ds, p);
  }
}

// §3.4.2: the stipple counter restarts at each Begin (each draw) and, for
// LINES, before every segment; strips and loops carry it on.
void draw_lines(const raster::DrawState& ds, const PrimitiveSetup& setup, const Workspace& ws,
                bool separate_segments) {
  std::array<raster::Vertex, 2> l;
  for (size_t i = 0; i + 1 < ws.elements.size(); i += 2) {
    if (separate_segments) raster::reset_line_stipple(ds);
    if (process_line(setup, ws, &ws.elements[i], l)) raster::line(ds, l[0], l[1]);
  }
}

// §3.5.5: in POINT and LINE modes the offset moves the vertices, clamped to
// the depth range [0, 1], as Mesa's draw module does.
void offset_vertices(const raster::DrawState& ds, GLenum mode, Fan& fan, int n) {
  const float offset = raster::polygon_offset(ds, mode, fan[0], fan[1], fan[2]);
  if (offset == 0.0f) return;
  for (int k = 0; k < n; ++k) fan[k].z = std::clamp(fan[k].z + offset, 0.0f, 1.0f);
}

// The bits of the fan's edges that are edges of the polygon (not diagonals).
uint32_t boundary_bits(const FanEdges& e, int n) {
  uint32_t bits = 0;
  for (int k = 0; k < n; ++k) bits |= uint32_t{e.edge[k]} << k;
  return bits;
}

// §3.5.4: the one place a polygon becomes what its mode rasterizes. In POINT
// mode its vertices take the point state, their sizes derived per vertex
// (§3.3). In LINE mode its boundary edges go in Mesa's order: a clipped
// polygon's from its first vertex on, a triangle's from its closing edge
// (corner 2 to 0) on. FILL mode antialiases when `smooth` (§3.5.3), with the
// outline of the quad or polygon the triangle belongs to when known.
void draw_polygon(const raster::DrawState& ds, GLenum mode, Fan& fan, int n, const FanEdges& e,
                  bool clipped, bool smooth, const raster::PolygonOutline* outline) {
  switch (mode) {
    case GL_POINT:
      offset_vertices(ds, mode, fan, n);
      for (int k = 0; k < n; ++k)
        if (e.edge[k]) raster::point(ds, fan[k]);
      return;
    case GL_LINE:
      offset_vertices(ds, mode, fan, n);
      for (int i = 0, k = clipped ? 0 : n - 1; i < n; ++i, k = (k + 1) % n)
        if (e.edge[k]) raster::line(ds, fan[k], fan[(k + 1) % n]);
      return;
    default:
      if (smooth) return raster::smooth_polygon(ds, fan.data(), n, boundary_bits(e, n), outline);
      for (int k = 2; k < n; ++k) raster::triangle(ds, fan[0], fan[k - 1], fan[k]);
      return;
  }
}

// How a draw's quads and polygons were split into triangles (assemble()).
struct Split {
  GLenum mode;
  QuadDiagonal diagonal;
  uint32_t count;  // vertices in the batch
};

// The batch vertices of the quad or polygon that triangle t belongs to, in
// order from the apex of the fan of triangles it was split into, and the
// triangle's place in that fan; 0 for separate triangles (and polygons of
// more than raster::kMaxOutline vertices).
int split_polygon(const Split& split, size_t t, uint32_t* out, int* piece) {
  const uint32_t q = static_cast<uint32_t>(t / 2);
  *piece = static_cast<int>(t % 2);
  auto set = [out](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    out[0] = a, out[1] = b, out[2] = c, out[3] = d;
    return 4;
  };
  switch (split.mode) {
    case GL_QUADS:  // (v0 v1 v2, v0 v2 v3) or (v0 v1 v3, v1 v2 v3)
      if (split.diagonal == QuadDiagonal::kPipeline)
        return set(4 * q + 3, 4 * q, 4 * q + 1, 4 * q + 2);
      return set(4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3);
    case GL_QUAD_STRIP: {  // quad a b c d = v2q, v2q+1, v2q+3, v2q+2
      const uint32_t a = 2 * q, b = a + 1, c = a + 3, d = a + 2;
      if (split.diagonal == QuadDiagonal::kFirstThird) return set(a, b, c, d);
      if (split.diagonal == QuadDiagonal::kPipeline) return set(c, d, a, b);
      return set(d, a, b, c);
    }
    case GL_POLYGON:  // the fan (v_i, v_i+1, v_0)
      if (split.count > static_cast<uint32_t>(raster::kMaxOutline)) return 0;
      for (uint32_t k = 0; k < split.count; ++k) out[k] = k;
      *piece = static_cast<int>(t);
      return static_cast<int>(split.count);
    default: return 0;
  }
}

// §3.5.3: the window outline of triangle t's quad or polygon, when none of
// its vertices needs clipping; else null.
const raster::PolygonOutline* smooth_outline(const Split& split, const Workspace& ws, size_t t,
                                             std::array<float, 2 * raster::kMaxOutline>& xy,
                                             raster::PolygonOutline& outline) {
  std::array<uint32_t, raster::kMaxOutline> v;
  const int n = split_polygon(split, t, v.data(), &outline.piece);
  for (int k = 0; k < n; ++k) {
    if (ws.clip_codes[v[k]] != 0) return nullptr;
    xy[2 * k] = ws.window[v[k]].x;
    xy[2 * k + 1] = ws.window[v[k]].y;
  }
  outline.xy = xy.data();
  outline.n = n;
  return n > 0 ? &outline : nullptr;
}

void draw_triangles(const raster::DrawState& ds, const PrimitiveSetup& setup, const Workspace& ws,
                    const Split& split) {
  const bool unfilled = setup.unfilled(), with_edges = setup.needs_edges();
  Fan fan;
  FanEdges edges;
  std::array<float, 2 * raster::kMaxOutline> outline_xy;
  raster::PolygonOutline outline;
  for (size_t i = 0; i + 3 < ws.elements.size(); i += 4) {
    if (with_edges) edges.boundary = ws.edges[i / 4];
    // §3.4.2: each polygon drawn in LINE mode starts the stipple afresh, as
    // its own Begin would (and as Mesa does).
    if (unfilled && (edges.boundary & kStartsPolygon)) raster::reset_line_stipple(ds);
    const int n = process_triangle(setup, ws, &ws.elements[i], fan, with_edges ? &edges : nullptr);
    if (n == 0) continue;
    const GLenum mode = unfilled ? setup.polygon_mode[edges.facing] : GL_FILL;
    const uint32_t* v = &ws.elements[i];
    const bool clipped = (ws.clip_codes[v[0]] | ws.clip_codes[v[1]] | ws.clip_codes[v[2]]) != 0;
    const bool smooth = setup.polygon_smooth && mode == GL_FILL;
    draw_polygon(ds, mode, fan, n, edges, clipped, smooth,
                 smooth ? smooth_outline(split, ws, i / 4, outline_xy, outline) : nullptr);
  }
}

// §3.5.4, §3.3: POINT-mode polygons' vertices take the size of points there.
void derive_point_sizes(const Context& ctx, GLenum mode, const PrimitiveSetup& setup,
                        const VertexBatch& batch, Workspace& ws) {
  ws.point_size.clear();
  if (elements_per_primitive(mode) != 4 || !setup.has_point_mode()) return;
  const PointSizer size(ctx);
  ws.point_size.resize(batch.size());
  for (size_t v = 0; v < batch.size(); ++v) ws.point_size[v] = size(batch.position[v]);
}

// Mesa sends a draw through its draw pipeline, which splits quads otherwise,
// when it has an unfilled polygon mode or the polygon stipple (a quad strip
// from EvalMesh2 keeps its own split). Mesa does so for a vertex to clip too,
// so that a quad's diagonal changes as it crosses the edge of the view
// volume; utahgl's never depends on clipping: each triangle of the split is
// clipped on its own, so what is visible of a quad interpolates as unclipped.
QuadDiagonal quad_diagonal(GLenum mode, QuadDiagonal diagonal, const PrimitiveSetup& setup) {
  const bool quads = mode == GL_QUADS || mode == GL_QUAD_STRIP;
  const bool pipeline = setup.unfilled() || setup.polygon_stipple;
  return quads && diagonal == QuadDiagonal::kFirstThird && pipeline ? QuadDiagonal::kPipeline
                                                                    : diagonal;
}

}  // namespace

Workspace& thread_workspace() {
  thread_local Workspace ws;
  return ws;
}

void draw(Context& ctx, GLenum mode, const VertexBatch& batch, QuadDiagonal diagonal) {
  if (ctx.draw_framebuffer == nullptr) return;
  Workspace& ws = thread_workspace();
  const PrimitiveSetup setup = make_primitive_setup(ctx);
  // A batch without its edge flags (none should come) draws every edge; they
  // matter in the POINT and LINE modes only, POLYGON_SMOOTH needs the diagonals.
  const bool flagged = batch.edge_flag.size() >= batch.size() && setup.unfilled();
  const EdgeOutput edges{
      flagged ? std::span<const uint8_t>(batch.edge_flag) : std::span<const uint8_t>(), ws.edges};
  const EdgeOutput* edge_output = setup.needs_edges() ? &edges : nullptr;
  diagonal = quad_diagonal(mode, diagonal, setup);
  assemble(mode, static_cast<uint32_t>(batch.size()), ws.elements, diagonal, edge_output);
  if (ws.elements.empty()) return;
  process_vertices(ctx, batch, setup, ws);
  derive_point_sizes(ctx, mode, setup, batch, ws);
  if (ctx.render_mode.mode != GL_RENDER) return select_or_feed_back(ctx, mode, setup, ws);
  const raster::DrawState& ds = raster::prepare(ctx);
  switch (elements_per_primitive(mode)) {
    case 1: draw_points(ds, PointSizer(ctx), batch, ws); break;
    case 2: draw_lines(ds, setup, ws, mode == GL_LINES); break;
    default:
      draw_triangles(ds, setup, ws, {mode, diagonal, static_cast<uint32_t>(batch.size())});
      break;
  }
}

}  // namespace utahgl::geometry
