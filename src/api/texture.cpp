// §3.8.12 texture objects, §3.8.4 texture parameters, §3.8.13 texture
// environments, §2.11.4 texture coordinate generation and §2.7 the active
// texture unit (tables 6.19-6.22): the state of state/texture.h other than
// the images, whose commands are not here.
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/mat4x4.hpp>
#include <vector>

#include "api/get_conversion.h"
#include "api/lists.h"
#include "api/variants.h"
#include "state/names.h"

namespace utahgl::api {
namespace {

// A name no GL enum has: what an out-of-range float converts to.
constexpr GLenum kNoEnum = 0xFFFFFFFFu;

// The index of a texture target, or -1 (INVALID_ENUM recorded).
int target_index(Context& ctx, GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: return kTexture1D;
    case GL_TEXTURE_2D: return kTexture2D;
    case GL_TEXTURE_3D: return kTexture3D;
    case GL_TEXTURE_CUBE_MAP: return kTextureCubeMap;
    default: record_error(ctx, GL_INVALID_ENUM); return -1;
  }
}

// Enum-valued parameters given as floats name the nearest integer (as Mesa).
GLenum as_enum(float v) {
  if (!(v >= 0.0f && v < 4294967296.0f)) return kNoEnum;
  return static_cast<GLenum>(std::llround(v));
}

GLint as_int(float v) { return rounded_to_int(v); }

// The values a Get command returns; colours convert to integers linearly (§6.1.2).
struct Values {
  std::array<double, 4> v{};
  int count = 0;
  bool color = false;

  void add(double x) { v[count++] = x; }
  void add_color(const glm::vec4& c) {
    for (int i = 0; i < 4; ++i) add(c[i]);
    color = true;
  }
};

template <typename T>
void write(const Values& values, T* out) {
  for (int i = 0; i < values.count; ++i) {
    if constexpr (std::is_same_v<T, GLint>)
      out[i] = values.color ? normalized_to_int(values.v[i]) : rounded_to_int(values.v[i]);
    else
      out[i] = static_cast<T>(values.v[i]);
  }
}

// ---------------------------------------------------------------------------
// §3.8.4: texture parameters.

bool valid_wrap(GLenum w) {
  return w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_REPEAT || w == GL_CLAMP_TO_BORDER ||
         w == GL_MIRRORED_REPEAT;
}

bool valid_min_filter(GLenum f) {
  return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST ||
         f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ||
         f == GL_LINEAR_MIPMAP_LINEAR;
}

bool valid_compare_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }  // 1.5: all eight

bool valid_depth_texture_mode(GLenum m) {
  return m == GL_LUMINANCE || m == GL_INTENSITY || m == GL_ALPHA;
}

// Records INVALID_ENUM unless `ok`; then stores the enum.
bool set_enum(Context& ctx, GLenum& field, GLenum value, bool ok) {
  if (reject(ctx, !ok, GL_INVALID_ENUM)) return false;
  field = value;
  return true;
}

bool set_level(Context& ctx, GLint& field, float v) {
  if (reject(ctx, std::isnan(v) || v < 0.0f, GL_INVALID_VALUE)) return false;
  field = as_int(v);
  return true;
}

// One TexParameter command on t; a failed one records its error and changes nothing.
void set_parameter(Context& ctx, TextureObject& t, GLenum pname, const glm::vec4& v) {
  const float s = v[0];
  const GLenum e = as_enum(s);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: set_enum(ctx, t.min_filter, e, valid_min_filter(e)); break;
    case GL_TEXTURE_MAG_FILTER:
      set_enum(ctx, t.mag_filter, e, e == GL_NEAREST || e == GL_LINEAR);
      break;
    case GL_TEXTURE_WRAP_S: set_enum(ctx, t.wrap_s, e, valid_wrap(e)); break;
    case GL_TEXTURE_WRAP_T: set_enum(ctx, t.wrap_t, e, valid_wrap(e)); break;
    case GL_TEXTURE_WRAP_R: set_enum(ctx, t.wrap_r, e, valid_wrap(e)); break;
    case GL_TEXTURE_BORDER_COLOR:
      t.border_color = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])};
      break;
    case GL_TEXTURE_PRIORITY: t.priority = clamp01(s); break;
    case GL_TEXTURE_MIN_LOD: t.min_lod = s; break;
    case GL_TEXTURE_MAX_LOD: t.max_lod = s; break;
    case GL_TEXTURE_BASE_LEVEL: set_level(ctx, t.base_level, s); break;
    case GL_TEXTURE_MAX_LEVEL: set_level(ctx, t.max_level, s); break;
    // §3.8.8: kept as given, clamped to MAX_TEXTURE_LOD_BIAS where the LOD is computed.
    case GL_TEXTURE_LOD_BIAS: t.lod_bias = s; break;
    case GL_DEPTH_TEXTURE_MODE:
      set_enum(ctx, t.depth_texture_mode, e, valid_depth_texture_mode(e));
      break;
    case GL_TEXTURE_COMPARE_MODE:
      set_enum(ctx, t.compare_mode, e, e == GL_NONE || e == GL_COMPARE_R_TO_TEXTURE);
      break;
    case GL_TEXTURE_COMPARE_FUNC: set_enum(ctx, t.compare_func, e, valid_compare_func(e)); break;
    case GL_GENERATE_MIPMAP: t.generate_mipmap = s != 0.0f; break;
    default: record_error(ctx, GL_INVALID_ENUM); break;  // RESIDENT included: Get only
  }
}

// Table 6.20-6.22: false when pname names no texture parameter.
bool parameter_values(const TextureObject& t, GLenum pname, Values& out) {
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out.add(t.min_filter); break;
    case GL_TEXTURE_MAG_FILTER: out.add(t.mag_filter); break;
    case GL_TEXTURE_WRAP_S: out.add(t.wrap_s); break;
    case GL_TEXTURE_WRAP_T: out.add(t.wrap_t); break;
    case GL_TEXTURE_WRAP_R: out.add(t.wrap_r); break;
    case GL_TEXTURE_BORDER_COLOR: out.add_color(t.border_color); break;
    case GL_TEXTURE_PRIORITY: out.add(t.priority); break;
    // §3.8.12: all textures are resident (utahgl's memory is all texture memory).
    case GL_TEXTURE_RESIDENT: out.add(GL_TRUE); break;
    case GL_TEXTURE_MIN_LOD: out.add(t.min_lod); break;
    case GL_TEXTURE_MAX_LOD: out.add(t.max_lod); break;
    case GL_TEXTURE_BASE_LEVEL: out.add(t.base_level); break;
    case GL_TEXTURE_MAX_LEVEL: out.add(t.max_level); break;
    case GL_TEXTURE_LOD_BIAS: out.add(t.lod_bias); break;
    case GL_DEPTH_TEXTURE_MODE: out.add(t.depth_texture_mode); break;
    case GL_TEXTURE_COMPARE_MODE: out.add(t.compare_mode); break;
    case GL_TEXTURE_COMPARE_FUNC: out.add(t.compare_func); break;
    case GL_GENERATE_MIPMAP: out.add(t.generate_mipmap ? 1.0 : 0.0); break;
    default: return false;
  }
  return true;
}

// The vector forms read four values for the border colour, one otherwise;
// integer colours map as signed colours (§3.8.4, table 2.9).
template <typename T>
glm::vec4 parameter_params(GLenum pname, const T* v, bool scalar) {
  glm::vec4 p(0.0f);
  const bool color = pname == GL_TEXTURE_BORDER_COLOR;
  const int n = color && !scalar ? 4 : 1;
  for (int i = 0; i < n; ++i) p[i] = color ? normalized(v[i]) : plain(v[i]);
  return p;
}

template <typename T>
void tex_parameter(GLenum target, GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(tex_parameter, target, pname, parameter_params(pname, v, scalar), scalar);
}

template <typename T>
void get_tex_parameter(GLenum target, GLenum pname, T* params) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  const int t = target_index(*ctx, target);
  if (t < 0) return;
  Values values;
  const TextureObject& object = *ctx->texture.active().bound[t];
  if (reject(*ctx, !parameter_values(object, pname, values), GL_INVALID_ENUM)) return;
  if (params) write(values, params);
}

// ---------------------------------------------------------------------------
// §3.8.13: texture environments and, for TEXTURE_FILTER_CONTROL, the unit's LOD bias.

bool valid_env_mode(GLenum m) {
  return m == GL_REPLACE || m == GL_MODULATE || m == GL_DECAL || m == GL_BLEND || m == GL_ADD ||
         m == GL_COMBINE;
}

// Table 3.24: COMBINE_ALPHA takes the functions without DOT3.
bool valid_combine(GLenum f, bool rgb) {
  switch (f) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT: return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: return rgb;
    default: return false;
  }
}

// Table 3.25: the sources, with ARB_texture_env_crossbar's TEXTUREn (1.4)
// for the units there are.
bool valid_source(GLenum s) {
  if (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kMaxTextureUnits) return true;
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS;
}

bool valid_operand(GLenum o, bool rgb) {
  if (o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA) return true;
  return rgb && (o == GL_SRC_COLOR || o == GL_ONE_MINUS_SRC_COLOR);
}

// SOURCE0_RGB ... OPERAND2_ALPHA: the index 0-2 of pname within its group of
// three starting at `first`, or -1.
int index_in(GLenum pname, GLenum first) {
  return pname >= first && pname < first + 3 ? static_cast<int>(pname - first) : -1;
}

void set_scale(Context& ctx, float& field, float s) {
  if (reject(ctx, s != 1.0f && s != 2.0f && s != 4.0f, GL_INVALID_VALUE)) return;
  field = s;
}

void set_env(Context& ctx, TextureEnv& env, GLenum pname, const glm::vec4& v) {
  const float s = v[0];
  const GLenum e = as_enum(s);
  if (int i = index_in(pname, GL_SOURCE0_RGB); i >= 0) {
    set_enum(ctx, env.source_rgb[i], e, valid_source(e));
    return;
  }
  if (int i = index_in(pname, GL_SOURCE0_ALPHA); i >= 0) {
    set_enum(ctx, env.source_alpha[i], e, valid_source(e));
    return;
  }
  if (int i = index_in(pname, GL_OPERAND0_RGB); i >= 0) {
    set_enum(ctx, env.operand_rgb[i], e, valid_operand(e, true));
    return;
  }
  if (int i = index_in(pname, GL_OPERAND0_ALPHA); i >= 0) {
    set_enum(ctx, env.operand_alpha[i], e, valid_operand(e, false));
    return;
  }
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: set_enum(ctx, env.mode, e, valid_env_mode(e)); break;
    case GL_TEXTURE_ENV_COLOR:
      env.color = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])};
      break;
    case GL_COMBINE_RGB: set_enum(ctx, env.combine_rgb, e, valid_combine(e, true)); break;
    case GL_COMBINE_ALPHA: set_enum(ctx, env.combine_alpha, e, valid_combine(e, false)); break;
    case GL_RGB_SCALE: set_scale(ctx, env.rgb_scale, s); break;
    case GL_ALPHA_SCALE: set_scale(ctx, env.alpha_scale, s); break;
    default: record_error(ctx, GL_INVALID_ENUM); break;
  }
}

// Table 6.19 (TEXTURE_ENV) and TEXTURE_FILTER_CONTROL's LOD bias; false when
// target or pname is unknown.
bool env_values(const TextureEnv& env, GLenum target, GLenum pname, Values& out) {
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return false;
    out.add(env.lod_bias);
    return true;
  }
  if (target != GL_TEXTURE_ENV) return false;
  if (int i = index_in(pname, GL_SOURCE0_RGB); i >= 0) {
    out.add(env.source_rgb[i]);
  } else if (int i = index_in(pname, GL_SOURCE0_ALPHA); i >= 0) {
    out.add(env.source_alpha[i]);
  } else if (int i = index_in(pname, GL_OPERAND0_RGB); i >= 0) {
    out.add(env.operand_rgb[i]);
  } else if (int i = index_in(pname, GL_OPERAND0_ALPHA); i >= 0) {
    out.add(env.operand_alpha[i]);
  } else {
    switch (pname) {
      case GL_TEXTURE_ENV_MODE: out.add(env.mode); break;
      case GL_TEXTURE_ENV_COLOR: out.add_color(env.color); break;
      case GL_COMBINE_RGB: out.add(env.combine_rgb); break;
      case GL_COMBINE_ALPHA: out.add(env.combine_alpha); break;
      case GL_RGB_SCALE: out.add(env.rgb_scale); break;
      case GL_ALPHA_SCALE: out.add(env.alpha_scale); break;
      default: return false;
    }
  }
  return true;
}

// The vector forms read four values for the colour, integers mapped as signed
// colours; a scalar form's one value converts plainly (Mesa's leniency, as Mesa).
template <typename T>
glm::vec4 env_params(GLenum pname, const T* v, bool scalar) {
  glm::vec4 p(0.0f);
  const bool color = pname == GL_TEXTURE_ENV_COLOR && !scalar;
  const int n = color ? 4 : 1;
  for (int i = 0; i < n; ++i) p[i] = color ? normalized(v[i]) : plain(v[i]);
  return p;
}

template <typename T>
void tex_env(GLenum target, GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(tex_env, target, pname, env_params(pname, v, scalar), scalar);
}

template <typename T>
void get_tex_env(GLenum target, GLenum pname, T* params) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  Values values;
  const bool known = env_values(ctx->texture.active().env, target, pname, values);
  if (reject(*ctx, !known, GL_INVALID_ENUM)) return;
  if (params) write(values, params);
}

// ---------------------------------------------------------------------------
// §2.11.4: texture coordinate generation.

// The index of S, T, R or Q, or -1 (INVALID_ENUM recorded).
int coord_index(Context& ctx, GLenum coord) {
  if (reject(ctx, coord < GL_S || coord > GL_Q, GL_INVALID_ENUM)) return -1;
  return static_cast<int>(coord - GL_S);
}

// SPHERE_MAP makes s and t only, REFLECTION_MAP and NORMAL_MAP s, t and r.
bool valid_gen_mode(GLenum mode, int coord) {
  switch (mode) {
    case GL_OBJECT_LINEAR:
    case GL_EYE_LINEAR: return true;
    case GL_SPHERE_MAP: return coord < 2;
    case GL_REFLECTION_MAP:
    case GL_NORMAL_MAP: return coord < 3;
    default: return false;
  }
}

template <typename T>
glm::dvec4 gen_params(GLenum pname, const T* v, bool scalar) {
  glm::dvec4 p(0.0);
  const int n = !scalar && (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) ? 4 : 1;
  for (int i = 0; i < n; ++i) p[i] = static_cast<double>(v[i]);
  return p;
}

template <typename T>
void tex_gen(GLenum coord, GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(tex_gen, coord, pname, gen_params(pname, v, scalar), scalar);
}

template <typename T>
void get_tex_gen(GLenum coord, GLenum pname, T* params) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  const int i = coord_index(*ctx, coord);
  if (i < 0) return;
  const TexGenCoord& g = ctx->texture.active().gen[i];
  Values values;
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: values.add(g.mode); break;
    case GL_OBJECT_PLANE:
      for (int k = 0; k < 4; ++k) values.add(g.object_plane[k]);
      break;
    case GL_EYE_PLANE:
      for (int k = 0; k < 4; ++k) values.add(g.eye_plane[k]);
      break;
    default: record_error(*ctx, GL_INVALID_ENUM); return;
  }
  if (params) write(values, params);
}

// ---------------------------------------------------------------------------
// §3.8.12: texture objects.

// §3.8.12: unbinds a deleted object from this context's units; they get the
// default object of its target.
void unbind(TextureState& state, const TextureObject* object) {
  for (TextureUnit& unit : state.units)
    for (int t = 0; t < kTextureTargetCount; ++t)
      if (unit.bound[t].get() == object) unit.bound[t] = state.defaults[t];
}

// The object `name` names, or nullptr (0, unused, or generated but never bound).
TextureObject* find(const TextureState& state, GLuint name) {
  if (name == 0) return nullptr;
  const auto it = state.objects->names.find(name);
  return it == state.objects->names.end() ? nullptr : it->second.get();
}

}  // namespace

void exec_tex_parameter(Context& ctx, GLenum target, GLenum pname, const glm::vec4& v,
                        bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const int t = target_index(ctx, target);
  if (t < 0) return;
  if (reject(ctx, scalar && pname == GL_TEXTURE_BORDER_COLOR, GL_INVALID_ENUM)) return;
  set_parameter(ctx, *ctx.texture.active().bound[t], pname, v);
}

void exec_tex_env(Context& ctx, GLenum target, GLenum pname, const glm::vec4& v, bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  TextureEnv& env = ctx.texture.active().env;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    // §3.8.8: kept as given, clamped where the LOD is computed.
    if (reject(ctx, pname != GL_TEXTURE_LOD_BIAS, GL_INVALID_ENUM)) return;
    env.lod_bias = v[0];
    return;
  }
  if (reject(ctx, target != GL_TEXTURE_ENV, GL_INVALID_ENUM)) return;
  const bool vector = pname == GL_TEXTURE_ENV_COLOR;
  if (reject(ctx, scalar && vector && !lenient(ctx, Leniency::kScalarTexEnv), GL_INVALID_ENUM))
    return;
  set_env(ctx, env, pname, v);
}

void exec_tex_gen(Context& ctx, GLenum coord, GLenum pname, const glm::dvec4& v, bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const int i = coord_index(ctx, coord);
  if (i < 0) return;
  TexGenCoord& g = ctx.texture.active().gen[i];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum mode = as_enum(static_cast<float>(v[0]));
      set_enum(ctx, g.mode, mode, valid_gen_mode(mode, i));
      return;
    }
    case GL_OBJECT_PLANE:
      if (reject(ctx, scalar && !lenient(ctx, Leniency::kScalarTexGen), GL_INVALID_ENUM)) return;
      g.object_plane = glm::vec4(v);
      return;
    case GL_EYE_PLANE: {
      if (reject(ctx, scalar && !lenient(ctx, Leniency::kScalarTexGen), GL_INVALID_ENUM)) return;
      // §2.11.4: to eye coordinates by the inverse of the model-view matrix in
      // force now, (p1 p2 p3 p4) M^-1.
      const glm::dmat4 inverse = glm::inverse(glm::dmat4(ctx.transform.modelview.top()));
      g.eye_plane = glm::vec4(v * inverse);
      return;
    }
    default: record_error(ctx, GL_INVALID_ENUM); return;
  }
}

// §2.7: TEXTURE0 + i for the units there are.
void exec_active_texture(Context& ctx, GLenum texture) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const bool known = texture >= GL_TEXTURE0 && texture < GL_TEXTURE0 + kMaxTextureUnits;
  if (reject(ctx, !known, GL_INVALID_ENUM)) return;
  ctx.texture.active_texture = texture - GL_TEXTURE0;
}

// §3.8.12: binding a name not naming an object yet (generated or not) makes
// one of the target, with the defaults of table 6.20; its target is fixed from
// then on. 0 binds the context's default object of the target.
void exec_bind_texture(Context& ctx, GLenum target, GLuint name) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const int t = target_index(ctx, target);
  if (t < 0) return;
  std::shared_ptr<TextureObject>& bound = ctx.texture.active().bound[t];
  if (name == 0) {
    bound = ctx.texture.defaults[t];
    return;
  }
  std::shared_ptr<TextureObject>& object = ctx.texture.objects->names[name];
  if (object && reject(ctx, object->target != t, GL_INVALID_OPERATION)) return;
  if (!object) {
    object = std::make_shared<TextureObject>();
    object->name = name;
    object->target = static_cast<TextureTarget>(t);
  }
  bound = object;
}

// §3.8.12: names without an object (and 0) are ignored; priorities clamp to [0, 1].
void exec_prioritize_textures(Context& ctx, GLsizei n, const std::vector<GLuint>& textures,
                              const std::vector<float>& priorities) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, n < 0, GL_INVALID_VALUE)) return;
  for (size_t i = 0; i < textures.size() && i < priorities.size(); ++i)
    if (TextureObject* object = find(ctx.texture, textures[i]))
      object->priority = clamp01(priorities[i]);
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

// §3.8.12: the names are marked used; the objects come with the first bind.
UTAHGL_EXPORT void APIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, n < 0, GL_INVALID_VALUE) || !textures) return;
  TextureObjects& objects = *ctx->texture.objects;
  generate_names(objects.names, objects.next_name, n, textures);
}

// §3.8.12: 0 and unused names are ignored. Bindings to a deleted object in
// this context revert to the default object; other contexts sharing it, and
// attribute stack entries, keep it alive through their shared_ptr.
UTAHGL_EXPORT void APIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, n < 0, GL_INVALID_VALUE) || !textures) return;
  for (GLsizei i = 0; i < n; ++i) {
    if (textures[i] == 0) continue;
    auto& names = ctx->texture.objects->names;
    const auto it = names.find(textures[i]);
    if (it == names.end()) continue;
    if (it->second) unbind(ctx->texture, it->second.get());
    names.erase(it);
  }
}

// §6.1.4: a name generated but never bound names no object yet.
UTAHGL_EXPORT GLboolean APIENTRY glIsTexture(GLuint texture) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx, GL_FALSE);
  return find(ctx->texture, texture) ? GL_TRUE : GL_FALSE;
}

UTAHGL_EXPORT void APIENTRY glBindTexture(GLenum target, GLuint texture) {
  UTAHGL_LISTED(bind_texture, target, texture);
}

UTAHGL_EXPORT void APIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures,
                                                 const GLclampf* priorities) {
  const size_t count = n > 0 && textures && priorities ? static_cast<size_t>(n) : 0;
  UTAHGL_LISTED(prioritize_textures, n, std::vector<GLuint>(textures, textures + count),
                std::vector<float>(priorities, priorities + count));
}

// §3.8.12: every texture is resident, so TRUE is returned and `residences`
// left alone, as the spec allows; 0 or a name without an object is
// INVALID_VALUE (FALSE returned).
UTAHGL_EXPORT GLboolean APIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures,
                                                       GLboolean* /*residences*/) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx, GL_FALSE);
  if (reject(*ctx, n < 0, GL_INVALID_VALUE) || !textures) return GL_FALSE;
  for (GLsizei i = 0; i < n; ++i)
    if (reject(*ctx, !find(ctx->texture, textures[i]), GL_INVALID_VALUE)) return GL_FALSE;
  return GL_TRUE;
}

UTAHGL_EXPORT void APIENTRY glActiveTexture(GLenum texture) {
  UTAHGL_LISTED(active_texture, texture);
}

// glTexParameter, glTexEnv and glTexGen (§3.8.4, §3.8.13, §2.11.4): for each
// type suffix the scalar form, the vector form and the query.
#define UTAHGL_TEXTURE_PARAMETER_COMMANDS(command, set, get, suffix, type)                         \
  UTAHGL_EXPORT void APIENTRY gl##command##suffix(GLenum a, GLenum pname, type param) {            \
    set(a, pname, &param, true);                                                                   \
  }                                                                                                \
  UTAHGL_EXPORT void APIENTRY gl##command##suffix##v(GLenum a, GLenum pname, const type* params) { \
    set(a, pname, params, false);                                                                  \
  }                                                                                                \
  UTAHGL_EXPORT void APIENTRY glGet##command##suffix##v(GLenum a, GLenum pname, type* params) {    \
    get(a, pname, params);                                                                         \
  }
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexParameter, tex_parameter, get_tex_parameter, f, GLfloat)
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexParameter, tex_parameter, get_tex_parameter, i, GLint)
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexEnv, tex_env, get_tex_env, f, GLfloat)
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexEnv, tex_env, get_tex_env, i, GLint)
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexGen, tex_gen, get_tex_gen, d, GLdouble)
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexGen, tex_gen, get_tex_gen, f, GLfloat)
UTAHGL_TEXTURE_PARAMETER_COMMANDS(TexGen, tex_gen, get_tex_gen, i, GLint)
#undef UTAHGL_TEXTURE_PARAMETER_COMMANDS
