// §6.1.14: attribute groups, the state glPushAttrib saves, glPopAttrib
// restores and glXCopyContext copies (GLX 1.4 §3.3.7), as listed once in
// state/attrib_groups.inc.
#pragma once

#include <GL/gl.h>

#include "state/context.h"
#include "state/texture_attribs.h"

namespace utahgl {

// One entry of the server attribute stack: the groups of `mask`, laid out as
// the Context paths attrib_groups.inc names (a field missing here is a compile
// error there). Groups outside the mask keep their initial values, unused.
struct ServerAttribs {
  GLbitfield mask = 0;
  CurrentState current;
  RasterPositionState raster_position;
  struct {
    decltype(TransformState::matrix_mode) matrix_mode;
    decltype(TransformState::normalize) normalize;
    decltype(TransformState::rescale_normal) rescale_normal;
    decltype(TransformState::viewport) viewport;
    decltype(TransformState::depth_range) depth_range;
    decltype(TransformState::clip_plane) clip_plane;
    decltype(TransformState::clip_plane_enabled) clip_plane_enabled;
  } transform{};
  LightingState lighting;
  PointState point;
  LineState line;
  PolygonState polygon;
  PolygonStippleState polygon_stipple;
  MultisampleState multisample;
  DepthState depth;
  ColorBufferState color_buffer;
  StencilState stencil;
  ScissorState scissor;
  FogState fog;
  AccumState accum;
  GLenum read_buffer;
  EvalState evaluators;
  HintState hints;
  struct {
    decltype(PixelState::transfer) transfer;
  } pixel{};
  struct {
    decltype(ListState::list_base) list_base;
  } lists{};
  SavedTexture texture;  // TEXTURE_BIT; its `units` also ENABLE_BIT
};

// One entry of the client attribute stack (GL_CLIENT_*_BIT groups).
struct ClientAttribs {
  GLbitfield mask = 0;
  PixelStoreState pack;
  PixelStoreState unpack;
  struct {
    decltype(VertexArrayState::arrays) arrays;
    decltype(VertexArrayState::array_buffer) array_buffer;
    decltype(VertexArrayState::element_array_buffer) element_array_buffer;
  } vertex_array{};
  struct {
    decltype(TextureState::client_active_texture) client_active_texture;  // table 6.6
  } texture{};
};

// The groups of `mask` of src, for the stack; may throw std::bad_alloc
// (EVAL_BIT copies the control points).
ServerAttribs save_attrib_groups(const Context& src, GLbitfield mask);
ClientAttribs save_client_attrib_groups(const Context& src, GLbitfield mask);

// Puts the saved groups back (moved, so it cannot fail) and marks the derived
// state dirty.
void restore_attrib_groups(ServerAttribs&& saved, Context& dst);
void restore_client_attrib_groups(ClientAttribs&& saved, Context& dst);

// glXCopyContext: the server groups of `mask` from src to dst, derived state
// of dst marked dirty. All or nothing: on std::bad_alloc dst is unchanged.
void copy_attrib_groups(const Context& src, Context& dst, GLbitfield mask);

}  // namespace utahgl
