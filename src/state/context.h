// The GL context: one struct per state table of the GL 1.5 specification
// (chapter 6), fields named after the GL_ names, defaults as the tables give.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <functional>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

#include "state/buffer_objects.h"
#include "state/evaluators.h"
#include "state/leniency.h"
#include "state/limits.h"
#include "state/lists.h"
#include "state/matrix_stack.h"
#include "state/pixel_transfer.h"
#include "state/query_objects.h"
#include "state/render_mode.h"
#include "state/texture.h"
#include "state/vertex_batch.h"

namespace utahgl {

struct Framebuffer;

// Table 6.5: current values and associated data.
struct CurrentState {
  glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 secondary_color{0.0f, 0.0f, 0.0f, 1.0f};        // §2.7 (1.4)
  TextureCoords texture_coords = initial_texture_coords();  // §2.7: one set per unit
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  float index = 1.0f;
  bool edge_flag = true;
  float fog_coord = 0.0f;  // §2.7 (1.4): CURRENT_FOG_COORDINATE
};

// Table 6.5: the current raster position (§2.13).
struct RasterPositionState {
  glm::vec4 position{0.0f, 0.0f, 0.0f, 1.0f};  // x_w, y_w, z_w and the clip w_c
  float distance = 0.0f;                       // eye distance, for fog
  glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  glm::vec4 secondary_color{0.0f, 0.0f, 0.0f, 1.0f};
  float index = 1.0f;
  TextureCoords texture_coords = initial_texture_coords();  // per unit
  bool valid = true;
};

// Tables 6.6-6.7: client vertex arrays (§2.8), one entry per array kind;
// one texture coordinate array per unit (§2.8: CLIENT_ACTIVE_TEXTURE selects
// the one the commands address), kTextureCoordArray + u for unit u.
enum ArrayKind {
  kVertexArray,
  kNormalArray,
  kColorArray,
  kTextureCoordArray,
  kTextureCoordArray1,
  kTextureCoordArray2,
  kTextureCoordArray3,
  kEdgeFlagArray,
  kIndexArray,
  kSecondaryColorArray,
  kFogCoordArray,  // 1.4
  kArrayKindCount
};

static_assert(kTextureCoordArray3 - kTextureCoordArray + 1 == kMaxTextureUnits);

inline ArrayKind texture_coord_array(GLuint unit) {
  return static_cast<ArrayKind>(kTextureCoordArray + unit);
}

struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;         // edge flags are GLboolean, kept as GL_UNSIGNED_BYTE
  GLsizei stride = 0;             // as given; 0 means tightly packed
  const void* pointer = nullptr;  // an offset into the store when buffer != 0
  GLuint buffer = 0;              // §2.9: ARRAY_BUFFER_BINDING when the pointer was set
};

struct VertexArrayState {
  std::array<ClientArray, kArrayKindCount> arrays{};
  GLuint array_buffer = 0;  // §2.9: ARRAY_BUFFER_BINDING, ELEMENT_ARRAY_BUFFER_BINDING
  GLuint element_array_buffer = 0;
  VertexBatch batch;  // reused by every array draw: no allocation in steady state

  VertexArrayState() {
    arrays[kSecondaryColorArray].size = 3;
    arrays[kNormalArray].size = 3;
    arrays[kEdgeFlagArray] = {false, 1, GL_UNSIGNED_BYTE, 0, nullptr};
    arrays[kIndexArray].size = 1;
    arrays[kFogCoordArray].size = 1;
  }
  ClientArray& operator[](ArrayKind k) { return arrays[k]; }
  const ClientArray& operator[](ArrayKind k) const { return arrays[k]; }
};

// Table 6.4: transformation state.
struct TransformState {
  GLenum matrix_mode = GL_MODELVIEW;
  MatrixStack modelview{kMaxModelviewStackDepth};
  MatrixStack projection{kMaxProjectionStackDepth};
  std::array<GLint, 4> viewport{0, 0, 0, 0};  // x, y, width, height
  std::array<double, 2> depth_range{0.0, 1.0};
  bool normalize = false;
  bool rescale_normal = false;
  // §2.12: the client clip planes in eye coordinates and their enables.
  std::array<glm::dvec4, kMaxClipPlanes> clip_plane{};
  std::array<bool, kMaxClipPlanes> clip_plane_enabled{};
};

// Table 6.11: per-light state; position and spot direction in eye coordinates.
struct Light {
  glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};
  float spot_exponent = 0.0f;
  float spot_cutoff = 180.0f;
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;
  bool enabled = false;
};

enum Face { kFront = 0, kBack = 1 };

// Tables 6.9-6.11: colouring and lighting.
struct LightingState {
  bool lighting = false;
  std::array<Light, kMaxLights> light{};
  Materials material{};
  glm::vec4 light_model_ambient{0.2f, 0.2f, 0.2f, 1.0f};
  bool light_model_local_viewer = false;
  bool light_model_two_side = false;
  GLenum light_model_color_control = GL_SINGLE_COLOR;
  bool color_material = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_parameter = GL_AMBIENT_AND_DIFFUSE;
  GLenum shade_model = GL_SMOOTH;
  bool color_sum = false;  // §3.9 (1.4): COLOR_SUM

  LightingState() {
    light[0].diffuse = glm::vec4(1.0f);
    light[0].specular = glm::vec4(1.0f);
  }
};

// Table 6.12: rasterization (polygons).
struct PolygonState {
  bool cull_face = false;
  GLenum cull_face_mode = GL_BACK;
  GLenum front_face = GL_CCW;
  std::array<GLenum, 2> polygon_mode{GL_FILL, GL_FILL};  // §3.5.4, indexed by Face
  bool polygon_stipple = false;                          // §3.5.6
  bool polygon_smooth = false;                           // §3.5.3 antialiasing
  float polygon_offset_factor = 0.0f;                    // §3.5.5
  float polygon_offset_units = 0.0f;
  bool polygon_offset_point = false;
  bool polygon_offset_line = false;
  bool polygon_offset_fill = false;
};

// Table 6.13: the polygon stipple (§3.5.6); bit x of row y covers window
// pixels (x + 32 i, y + 32 j). All ones by default.
struct PolygonStippleState {
  std::array<uint32_t, 32> pattern;
  PolygonStippleState() { pattern.fill(~0u); }
};

// §3.2.1: multisampling (the Multisampling table of §6.2, MULTISAMPLE_BIT; the
// four flags are also enables). SAMPLE_BUFFERS and SAMPLES are the framebuffer's.
struct MultisampleState {
  bool multisample = true;
  bool sample_alpha_to_coverage = false;
  bool sample_alpha_to_one = false;
  bool sample_coverage = false;
  float sample_coverage_value = 1.0f;  // clamped to [0, 1] when given
  bool sample_coverage_invert = false;
};

// Table 6.12: points (§3.3), with the point parameters of GL 1.4.
struct PointState {
  float point_size = 1.0f;
  float point_size_min = 0.0f;
  float point_size_max = kMaxPointSize;
  float point_fade_threshold_size = 1.0f;
  glm::vec3 point_distance_attenuation{1.0f, 0.0f, 0.0f};  // a, b, c of §3.3
  bool point_smooth = false;  // §3.3: antialiased points (also an enable)
};

// Table 6.12: lines (§3.4).
struct LineState {
  float line_width = 1.0f;
  bool line_stipple = false;
  GLushort line_stipple_pattern = 0xffff;
  GLint line_stipple_repeat = 1;
  bool line_smooth = false;  // §3.4.2: antialiased lines (also an enable)
};

// Tables 6.16-6.17: depth test and framebuffer control.
struct DepthState {
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool depth_writemask = true;
  double depth_clear_value = 1.0;
};

// Tables 6.16-6.17: the stencil test (§4.1.5), its writemask and clear value.
// The reference and masks are kept as given, clamped or masked to the buffer's
// bits when used. The masks start as the 1's of 8 bits, the deepest stencil
// buffer offered, as in Mesa.
struct StencilState {
  bool stencil_test = false;
  GLenum stencil_func = GL_ALWAYS;
  GLuint stencil_value_mask = 0xffu;
  GLint stencil_ref = 0;
  GLenum stencil_fail = GL_KEEP;
  GLenum stencil_pass_depth_fail = GL_KEEP;
  GLenum stencil_pass_depth_pass = GL_KEEP;
  GLuint stencil_writemask = 0xffu;
  GLint stencil_clear_value = 0;
};

// Table 6.15: the scissor test (§4.1.2); the box starts as the window's size,
// set at the first MakeCurrent with the viewport.
struct ScissorState {
  bool scissor_test = false;
  std::array<GLint, 4> scissor_box{0, 0, 0, 0};  // x, y, width, height
};

// Table 6.17: ACCUM_CLEAR_VALUE (§4.2.3), clamped to [-1, 1] when given.
struct AccumState {
  glm::vec4 accum_clear_value{0.0f};
};

// Tables 6.15, 6.17: alpha test (§4.1.4), blending (§4.1.7), dithering
// (§4.1.8), logic op (§4.1.10), the draw buffer, clear colour and writemask
// (§4.2).
struct ColorBufferState {
  GLenum draw_buffer = GL_FRONT;  // §4.2.1: BACK once a double-buffered face sets it
  bool alpha_test = false;
  GLenum alpha_test_func = GL_ALWAYS;
  float alpha_test_ref = 0.0f;  // clamped to [0, 1] when given
  bool blend = false;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_equation = GL_FUNC_ADD;  // one for RGB and alpha in GL 1.x
  glm::vec4 blend_color{0.0f, 0.0f, 0.0f, 0.0f};
  bool color_logic_op = false;
  bool index_logic_op = false;  // §4.1.10: applies in colour index mode only
  GLenum logic_op_mode = GL_COPY;
  glm::vec4 color_clear_value{0.0f, 0.0f, 0.0f, 0.0f};
  std::array<bool, 4> color_writemask{true, true, true, true};
  // §4.2.2-4.2.3: colour index state, kept (and pushed) in RGBA mode too,
  // where no buffer holds indices.
  float index_clear_value = 0.0f;
  GLuint index_writemask = ~0u;
  bool dither = true;
};

// Table 6.9: fog (§3.10).
struct FogState {
  bool fog = false;
  GLenum fog_mode = GL_EXP;
  float fog_density = 1.0f;
  float fog_start = 0.0f;
  float fog_end = 1.0f;
  float fog_index = 0.0f;
  glm::vec4 fog_color{0.0f, 0.0f, 0.0f, 0.0f};
  GLenum fog_coordinate_source = GL_FRAGMENT_DEPTH;  // 1.4
};

// Tables 6.18-6.19: pixel storage, one set for packing and one for unpacking.
struct PixelStoreState {
  bool swap_bytes = false;
  bool lsb_first = false;
  GLint row_length = 0;
  GLint skip_rows = 0;
  GLint skip_pixels = 0;
  GLint alignment = 4;
  GLint image_height = 0;  // 1.2, for 3D images
  GLint skip_images = 0;
};

// Table 6.25: hints.
struct HintState {
  GLenum perspective_correction_hint = GL_DONT_CARE;
  GLenum point_smooth_hint = GL_DONT_CARE;
  GLenum line_smooth_hint = GL_DONT_CARE;
  GLenum polygon_smooth_hint = GL_DONT_CARE;
  GLenum fog_hint = GL_DONT_CARE;
  GLenum generate_mipmap_hint = GL_DONT_CARE;      // 1.4 (§3.8.8)
  GLenum texture_compression_hint = GL_DONT_CARE;  // 1.3 (§3.8.1)
};

// glBegin/glEnd bookkeeping (§2.6).
struct BeginEndState {
  bool inside = false;
  GLenum mode = 0;
  VertexBatch batch;
  int texture_units = 1;  // the units whose coordinates the batch keeps, set at Begin
};

// §6.1.14: the server and client attribute stacks of glPushAttrib and
// glPushClientAttrib; their entries (state/attrib_groups.h) are incomplete
// here, so they are held by shared_ptr, as the lists are.
struct ServerAttribs;
struct ClientAttribs;
struct AttribStacks {
  std::vector<std::shared_ptr<ServerAttribs>> server;
  std::vector<std::shared_ptr<ClientAttribs>> client;
};

// Dirty bits for lazily derived state (DerivedState); the per-draw setup of
// lighting and rasterization is cheap enough to build on every draw.
enum Dirty : uint32_t {
  kDirtyMatrices = 1u << 0,
  kDirtyAll = ~0u,
};

// Derived state, recomputed when a dirty bit says so (never per vertex).
struct DerivedState {
  glm::mat4 modelview_projection{1.0f};
  glm::mat3 normal_matrix{1.0f};  // inverse transpose of the modelview's upper 3x3
  float rescale_factor = 1.0f;    // §2.11.3
};

struct Context {
  CurrentState current;
  RasterPositionState raster_position;
  VertexArrayState vertex_array;
  TransformState transform;
  LightingState lighting;
  PointState point;
  LineState line;
  PolygonState polygon;
  PolygonStippleState polygon_stipple;
  MultisampleState multisample;
  DepthState depth;
  StencilState stencil;
  ScissorState scissor;
  ColorBufferState color_buffer;
  FogState fog;
  AccumState accum;
  GLenum read_buffer = GL_FRONT;  // §4.3.2, table 6.28 (PIXEL_MODE_BIT)
  PixelStoreState pack;
  PixelStoreState unpack;
  PixelState pixel;  // §3.6.3-3.6.5: transfer modes, zoom, maps
  HintState hints;
  EvalState evaluators;
  TextureState texture;  // §3.8, tables 6.19-6.22; the texture matrices are per unit
  BeginEndState begin_end;
  std::shared_ptr<BufferObjects> buffers = std::make_shared<BufferObjects>();
  QueryState queries;
  ListState lists;
  AttribStacks attrib_stacks;
  RenderModeState render_mode;  // §5.2-5.3

  GLenum error = GL_NO_ERROR;
  // Read at creation (state/leniency.h): UTAHGL_STRICT turns Mesa's leniencies
  // off, UTAHGL_DEBUG_ERRORS logs each recorded error.
  bool strict = strict_from_environment();
  bool log_errors = log_errors_from_environment();
  uint32_t dirty = kDirtyAll;
  DerivedState derived;

  Framebuffer* draw_framebuffer = nullptr;
  Framebuffer* read_framebuffer = nullptr;  // §4.3: ReadPixels' source (GLX may differ)
  // The window system's side, set by the face (GLX) that made the context
  // current: Flush and Finish show a single-buffered drawable (§5.5); Viewport
  // looks at the window's size, since programs answer a resize with one.
  std::function<void()> flush_front;
  std::function<void()> follow_window;
  bool viewport_initialized = false;
  // The drawable kind's colour buffers (§4.2.1): a back buffer exists only
  // for double-buffered configurations (GLX); OSMesa's single buffer is FRONT.
  bool double_buffered = false;  // first MakeCurrent sets viewport to the buffer size

  // Test hook (UTAHGL_DEBUG_SUBPIXEL_SHIFT): window-space offset in 1/256 pixel,
  // added after snapping, so the conformance runner can tell edge pixels.
  int debug_subpixel_shift_x = 0;
  int debug_subpixel_shift_y = 0;
};

// §2.8: the array a client-array command names: TEXTURE_COORD_ARRAY is the
// client active unit's.
inline ArrayKind client_array(const Context& c, ArrayKind k) {
  return k == kTextureCoordArray ? texture_coord_array(c.texture.client_active_texture) : k;
}

// §2.7: TEXTURE0 + i names unit i, for the units there are.
inline bool texture_unit_target(GLenum target) {
  return target >= GL_TEXTURE0 && target < GL_TEXTURE0 + kMaxTextureUnits;
}

// The units whose texture coordinates a draw carries through the pipeline:
// unit 0 always (feedback reports it, §5.3) up to the last unit enabled for
// texturing; the others cannot affect what is drawn.
inline int texture_coordinate_units(const TextureState& t) {
  for (int u = kMaxTextureUnits - 1; u > 0; --u)
    for (bool on : t.units[u].enabled)
      if (on) return u + 1;
  return 1;
}

// §2.5: only the first error is kept until glGetError reads it.
inline void record_error(Context& ctx, GLenum error) {
  if (ctx.log_errors) log_error(error);
  if (ctx.error == GL_NO_ERROR) ctx.error = error;
}

// True when a call GL 1.5 rejects but Mesa accepts is to be accepted
// (state/leniencies.inc names each case `l`).
inline bool lenient(const Context& ctx, [[maybe_unused]] Leniency l) { return !ctx.strict; }

// A share list (GLX share_list, OSMesa's sharelist): display lists, buffer
// objects and texture objects become common to both contexts.
inline void share_objects(const Context& from, Context& to) {
  to.buffers = from.buffers;
  to.lists.lists = from.lists.lists;
  to.texture.objects = from.texture.objects;
}

// The calling thread's current context, or nullptr.
Context* current_context();
void set_current_context(Context* ctx);

}  // namespace utahgl
