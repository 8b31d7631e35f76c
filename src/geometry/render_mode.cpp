#include "geometry/render_mode.h"

#include "geometry/assembly.h"
#include "geometry/feedback.h"
#include "geometry/select.h"

namespace utahgl::geometry {
namespace {

// §5.2-5.3: the clip volume is the view volume: the side planes without the
// rasterizer's guard band.
ClipPlanes view_volume(ClipPlanes planes) {
  for (int i = 0; i < kClipPlaneCount; ++i) {
    if ((1u << i) & (kClipLeft | kClipRight | kClipBottom | kClipTop))
      planes.plane[i].coefficients.w = 1.0;
  }
  return planes;
}

// §3.5.4: a polygon in POINT or LINE mode, as draw_polygon rasterizes it:
// the vertices that start a boundary edge, or the boundary edges in the
// same order (a clipped polygon's from its first vertex on, a triangle's
// from its closing edge on).
template <typename Sink>
void unfilled_polygon(GLenum mode, const Fan& fan, int n, const FanEdges& e, bool clipped,
                      bool& reset, Sink& sink) {
  if (mode == GL_POINT) {
    for (int k = 0; k < n; ++k)
      if (e.edge[k]) sink.point(fan[k]);
    return;
  }
  for (int i = 0, k = clipped ? 0 : n - 1; i < n; ++i, k = (k + 1) % n) {
    if (!e.edge[k]) continue;
    sink.line({fan[k], fan[(k + 1) % n]}, reset);
    reset = false;
  }
}

// The triangles of a draw; a sink with kPolygonMode sees an unfilled one as
// its points or lines, whose stipple restarts with each polygon as it does in
// rasterization (draw_triangles).
template <typename Sink>
void walk_polygons(const PrimitiveSetup& setup, const Workspace& ws, Sink& sink) {
  const std::vector<uint32_t>& e = ws.elements;
  const bool unfilled = Sink::kPolygonMode && setup.unfilled();
  Fan fan;
  FanEdges edges;
  bool reset = true;
  for (size_t i = 0; i + 3 < e.size(); i += 4) {
    if (unfilled) edges.boundary = ws.edges[i / 4];
    if (unfilled && (edges.boundary & kStartsPolygon)) reset = true;
    const int n = process_triangle(setup, ws, &e[i], fan, unfilled ? &edges : nullptr);
    if (n == 0) continue;
    const GLenum polygon_mode = unfilled ? setup.polygon_mode[edges.facing] : GL_FILL;
    if (polygon_mode == GL_FILL) {
      sink.polygon(fan, n);
      continue;
    }
    const uint32_t* v = &e[i];
    const bool clipped = (ws.clip_codes[v[0]] | ws.clip_codes[v[1]] | ws.clip_codes[v[2]]) != 0;
    unfilled_polygon(polygon_mode, fan, n, edges, clipped, reset, sink);
  }
}

// Walks the primitives as rasterization would see them. A line starts the
// stipple pattern anew (§3.4.2) when it is an independent segment or the
// first segment drawn of a strip or loop.
template <typename Sink>
void walk(GLenum mode, const PrimitiveSetup& setup, const Workspace& ws, Sink& sink) {
  const std::vector<uint32_t>& e = ws.elements;
  switch (elements_per_primitive(mode)) {
    case 1: {
      raster::Vertex p;
      for (uint32_t v : e)
        if (process_point(ws, v, p)) sink.point(p);
      break;
    }
    case 2: {
      std::array<raster::Vertex, 2> l;
      bool reset = true;
      for (size_t i = 0; i + 1 < e.size(); i += 2) {
        if (!process_line(setup, ws, &e[i], l)) continue;
        sink.line(l, reset || mode == GL_LINES);
        reset = false;
      }
      break;
    }
    default: walk_polygons(setup, ws, sink);
  }
}

// §5.2: a polygon that reaches the clip volume hits whatever its polygon
// mode; the hit's depths are those of all its (clipped) vertices.
struct SelectSink {
  static constexpr bool kPolygonMode = false;
  SelectionState& s;
  void point(const raster::Vertex& p) { record_hit(s, p.z); }
  void line(const std::array<raster::Vertex, 2>& l, bool) {
    record_hit(s, l[0].z);
    record_hit(s, l[1].z);
  }
  void polygon(const Fan& fan, int n) {
    for (int k = 0; k < n; ++k) record_hit(s, fan[k].z);
  }
};

// §5.3, table 5.3: the tokens. Polygons come after their polygon mode: a
// polygon token only for the FILL mode.
struct FeedbackSink {
  static constexpr bool kPolygonMode = true;
  FeedbackState& f;
  void point(const raster::Vertex& p) {
    feedback_token(f, GL_POINT_TOKEN);
    feedback_vertex(f, p);
  }
  void line(const std::array<raster::Vertex, 2>& l, bool reset) {
    feedback_token(f, reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN);
    feedback_vertex(f, l[0]);
    feedback_vertex(f, l[1]);
  }
  void polygon(const Fan& fan, int n) {
    feedback_token(f, GL_POLYGON_TOKEN);
    feedback_token(f, static_cast<GLfloat>(n));
    for (int k = 0; k < n; ++k) feedback_vertex(f, fan[k]);
  }
};

}  // namespace

void select_or_feed_back(Context& ctx, GLenum mode, const PrimitiveSetup& setup, Workspace& ws) {
  PrimitiveSetup exact = setup;
  exact.planes = view_volume(setup.planes);
  compute_clip_codes(exact.planes, ws.clip, ws.clip_codes);
  if (ctx.render_mode.mode == GL_SELECT) {
    SelectSink sink{ctx.render_mode.select};
    walk(mode, exact, ws, sink);
  } else {
    FeedbackSink sink{ctx.render_mode.feedback};
    walk(mode, exact, ws, sink);
  }
}

}  // namespace utahgl::geometry
