// §2.14: lighting, materials, colour material and the shade model.
#include <glm/mat3x3.hpp>
#include <type_traits>

#include "api/get_conversion.h"
#include "api/lists.h"
#include "api/variants.h"
#include "state/color_material.h"

namespace utahgl::api {
namespace {

Light* light_of(Context& ctx, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return nullptr;
  return &ctx.lighting.light[light - GL_LIGHT0];
}

bool valid_spot_cutoff(float c) { return (c >= 0.0f && c <= 90.0f) || c == 180.0f; }

// The scalar forms take only the scalar parameters.
bool scalar_light_pname(GLenum p) {
  return p == GL_SPOT_EXPONENT || p == GL_SPOT_CUTOFF || p == GL_CONSTANT_ATTENUATION ||
         p == GL_LINEAR_ATTENUATION || p == GL_QUADRATIC_ATTENUATION;
}

// Mesa's leniency: a scalar form names any parameter, as (v, 0, 0, 0).
bool scalar_light_accepted(const Context& ctx, GLenum p) {
  return scalar_light_pname(p) || lenient(ctx, Leniency::kScalarLight);
}

bool color_pname(GLenum p) {
  return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION ||
         p == GL_AMBIENT_AND_DIFFUSE || p == GL_LIGHT_MODEL_AMBIENT;
}

// How many values pname takes (0: unknown, the command fails when it executes).
int param_count(GLenum p) {
  if (color_pname(p) || p == GL_POSITION) return 4;
  if (p == GL_SPOT_DIRECTION || p == GL_COLOR_INDEXES) return 3;
  const bool one = scalar_light_pname(p) || p == GL_SHININESS || p == GL_LIGHT_MODEL_LOCAL_VIEWER ||
                   p == GL_LIGHT_MODEL_TWO_SIDE || p == GL_LIGHT_MODEL_COLOR_CONTROL;
  return one ? 1 : 0;
}

// The parameters as the command reads them, once: colours given as integers
// map as signed colours (§2.14.2, table 2.9), everything else converts plainly.
// A scalar form has one value.
template <typename T>
glm::vec4 params_of(GLenum pname, const T* v, bool scalar) {
  glm::vec4 p(0.0f);
  const int n = scalar ? 1 : param_count(pname);
  for (int i = 0; i < n; ++i) p[i] = color_pname(pname) ? normalized(v[i]) : plain(v[i]);
  return p;
}

void set_light(Context& ctx, Light& l, GLenum pname, const glm::vec4& v) {
  const glm::mat4& mv = ctx.transform.modelview.top();
  const float s = v[0];
  switch (pname) {
    case GL_AMBIENT: l.ambient = v; break;
    case GL_DIFFUSE: l.diffuse = v; break;
    case GL_SPECULAR: l.specular = v; break;
    // §2.14.2: position and direction go to eye coordinates now, with the
    // modelview in force at this call.
    case GL_POSITION: l.position = mv * v; break;
    case GL_SPOT_DIRECTION: l.spot_direction = glm::mat3(mv) * glm::vec3(v); break;
    case GL_SPOT_EXPONENT:
      if (reject(ctx, !(s >= 0.0f && s <= 128.0f), GL_INVALID_VALUE)) return;
      l.spot_exponent = s;
      break;
    case GL_SPOT_CUTOFF:
      if (reject(ctx, !valid_spot_cutoff(s), GL_INVALID_VALUE)) return;
      l.spot_cutoff = s;
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (reject(ctx, !(s >= 0.0f), GL_INVALID_VALUE)) return;
      float* k = pname == GL_CONSTANT_ATTENUATION ? &l.constant_attenuation
                 : pname == GL_LINEAR_ATTENUATION ? &l.linear_attenuation
                                                  : &l.quadratic_attenuation;
      *k = s;
      break;
    }
    default: record_error(ctx, GL_INVALID_ENUM); return;
  }
}

// A null parameter pointer names nothing to compile: the command fails at once.
template <typename T>
void light(GLenum name, GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(light, name, pname, params_of(pname, v, scalar), scalar);
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  record_error(*ctx, GL_INVALID_ENUM);
}

template <typename T>
void light_model(GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(light_model, pname, params_of(pname, v, scalar), scalar);
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  record_error(*ctx, GL_INVALID_VALUE);
}

bool valid_face(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

// §2.14.3: with COLOR_MATERIAL on, the tracked parameters come from the
// colour; Material leaves them alone (as Mesa does).
void keep_tracked(const LightingState& l, Face f, const Material& old, Material& m) {
  if (!l.color_material || !color_material_tracks_face(l.color_material_face, f)) return;
  switch (l.color_material_parameter) {
    case GL_AMBIENT: m.ambient = old.ambient; break;
    case GL_DIFFUSE: m.diffuse = old.diffuse; break;
    case GL_SPECULAR: m.specular = old.specular; break;
    case GL_EMISSION: m.emission = old.emission; break;
    default: m.ambient = old.ambient, m.diffuse = old.diffuse; break;
  }
}

bool set_material(Context& ctx, Material& m, GLenum pname, const glm::vec4& v) {
  switch (pname) {
    case GL_AMBIENT: m.ambient = v; return true;
    case GL_DIFFUSE: m.diffuse = v; return true;
    case GL_SPECULAR: m.specular = v; return true;
    case GL_EMISSION: m.emission = v; return true;
    case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = v; return true;
    case GL_SHININESS:
      if (reject(ctx, !(v[0] >= 0.0f && v[0] <= 128.0f), GL_INVALID_VALUE)) return false;
      m.shininess = v[0];
      return true;
    case GL_COLOR_INDEXES: m.color_indexes = glm::vec3(v); return true;
    default: record_error(ctx, GL_INVALID_ENUM); return false;
  }
}

// §2.6.3: Material is allowed between Begin and End and applies from the next
// vertex on; the batch keeps the materials at Begin and each change.
template <typename T>
void material(GLenum face, GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(material, face, pname, params_of(pname, v, scalar), scalar);
  UTAHGL_CONTEXT(ctx);
  if (reject(*ctx, scalar && pname != GL_SHININESS, GL_INVALID_ENUM)) return;
  if (reject(*ctx, !valid_face(face), GL_INVALID_ENUM)) return;
  record_error(*ctx, GL_INVALID_VALUE);
}

template <typename T>
void put(T* out, const float* v, int n, bool color) {
  for (int i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, GLint>)
      out[i] = color ? normalized_to_int(v[i]) : rounded_to_int(v[i]);
    else
      out[i] = v[i];
  }
}

template <typename T>
void get_light(GLenum name, GLenum pname, T* out) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  const Light* l = light_of(*ctx, name);
  if (reject(*ctx, !l, GL_INVALID_ENUM)) return;
  if (!out) return;
  switch (pname) {
    case GL_AMBIENT: put(out, &l->ambient[0], 4, true); break;
    case GL_DIFFUSE: put(out, &l->diffuse[0], 4, true); break;
    case GL_SPECULAR: put(out, &l->specular[0], 4, true); break;
    case GL_POSITION: put(out, &l->position[0], 4, false); break;
    case GL_SPOT_DIRECTION: put(out, &l->spot_direction[0], 3, false); break;
    case GL_SPOT_EXPONENT: put(out, &l->spot_exponent, 1, false); break;
    case GL_SPOT_CUTOFF: put(out, &l->spot_cutoff, 1, false); break;
    case GL_CONSTANT_ATTENUATION: put(out, &l->constant_attenuation, 1, false); break;
    case GL_LINEAR_ATTENUATION: put(out, &l->linear_attenuation, 1, false); break;
    case GL_QUADRATIC_ATTENUATION: put(out, &l->quadratic_attenuation, 1, false); break;
    default: record_error(*ctx, GL_INVALID_ENUM); break;
  }
}

template <typename T>
void get_material(GLenum face, GLenum pname, T* out) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, face != GL_FRONT && face != GL_BACK, GL_INVALID_ENUM)) return;
  if (!out) return;
  const Material& m = ctx->lighting.material[face == GL_FRONT ? kFront : kBack];
  switch (pname) {
    case GL_AMBIENT: put(out, &m.ambient[0], 4, true); break;
    case GL_DIFFUSE: put(out, &m.diffuse[0], 4, true); break;
    case GL_SPECULAR: put(out, &m.specular[0], 4, true); break;
    case GL_EMISSION: put(out, &m.emission[0], 4, true); break;
    case GL_SHININESS: put(out, &m.shininess, 1, false); break;
    case GL_COLOR_INDEXES: put(out, &m.color_indexes[0], 3, false); break;
    default: record_error(*ctx, GL_INVALID_ENUM); break;
  }
}

}  // namespace

void exec_light(Context& ctx, GLenum name, GLenum pname, const glm::vec4& params, bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, scalar && !scalar_light_accepted(ctx, pname), GL_INVALID_ENUM)) return;
  Light* l = light_of(ctx, name);
  if (reject(ctx, !l, GL_INVALID_ENUM)) return;
  set_light(ctx, *l, pname, params);
}

void exec_light_model(Context& ctx, GLenum pname, const glm::vec4& v, bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const bool vector = pname == GL_LIGHT_MODEL_AMBIENT;
  if (reject(ctx, scalar && vector && !lenient(ctx, Leniency::kScalarLightModel), GL_INVALID_ENUM))
    return;
  LightingState& l = ctx.lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: l.light_model_ambient = v; break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: l.light_model_local_viewer = v[0] != 0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: l.light_model_two_side = v[0] != 0; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto mode = static_cast<GLenum>(v[0]);
      const bool known = mode == GL_SINGLE_COLOR || mode == GL_SEPARATE_SPECULAR_COLOR;
      if (reject(ctx, !known, GL_INVALID_ENUM)) return;
      l.light_model_color_control = mode;
      break;
    }
    default: record_error(ctx, GL_INVALID_ENUM); return;
  }
}

bool apply_material(Context& ctx, GLenum face, GLenum pname, const glm::vec4& v, bool scalar) {
  if (reject(ctx, scalar && pname != GL_SHININESS, GL_INVALID_ENUM)) return false;
  if (reject(ctx, !valid_face(face), GL_INVALID_ENUM)) return false;
  for (Face f : {kFront, kBack}) {
    if (!color_material_tracks_face(face, f)) continue;
    Material& m = ctx.lighting.material[f];
    Material scratch = m;
    if (!set_material(ctx, scratch, pname, v)) return false;
    keep_tracked(ctx.lighting, f, m, scratch);
    m = scratch;
  }
  return true;
}

void exec_material(Context& ctx, GLenum face, GLenum pname, const glm::vec4& v, bool scalar) {
  VertexBatch& batch = ctx.begin_end.batch;
  const Materials before = ctx.lighting.material;
  if (!apply_material(ctx, face, pname, v, scalar) || !ctx.begin_end.inside) return;
  if (batch.material_changes.empty()) batch.begin_materials = before;
  batch.change_materials(static_cast<uint32_t>(batch.size()), ctx.lighting.material);
}

void exec_color_material(Context& ctx, GLenum face, GLenum mode) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const bool known_mode = mode == GL_EMISSION || mode == GL_AMBIENT || mode == GL_DIFFUSE ||
                          mode == GL_SPECULAR || mode == GL_AMBIENT_AND_DIFFUSE;
  if (reject(ctx, !valid_face(face) || !known_mode, GL_INVALID_ENUM)) return;
  LightingState& l = ctx.lighting;
  l.color_material_face = face;
  l.color_material_parameter = mode;
  if (l.color_material) apply_color_material(l, ctx.current.color);
}

void exec_shade_model(Context& ctx, GLenum mode) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, mode != GL_FLAT && mode != GL_SMOOTH, GL_INVALID_ENUM)) return;
  ctx.lighting.shade_model = mode;
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glLightf(GLenum l, GLenum p, GLfloat v) { light(l, p, &v, true); }
UTAHGL_EXPORT void APIENTRY glLighti(GLenum l, GLenum p, GLint v) { light(l, p, &v, true); }
UTAHGL_EXPORT void APIENTRY glLightfv(GLenum l, GLenum p, const GLfloat* v) {
  light(l, p, v, false);
}
UTAHGL_EXPORT void APIENTRY glLightiv(GLenum l, GLenum p, const GLint* v) { light(l, p, v, false); }
UTAHGL_EXPORT void APIENTRY glGetLightfv(GLenum l, GLenum p, GLfloat* v) { get_light(l, p, v); }
UTAHGL_EXPORT void APIENTRY glGetLightiv(GLenum l, GLenum p, GLint* v) { get_light(l, p, v); }

UTAHGL_EXPORT void APIENTRY glLightModelf(GLenum p, GLfloat v) { light_model(p, &v, true); }
UTAHGL_EXPORT void APIENTRY glLightModeli(GLenum p, GLint v) { light_model(p, &v, true); }
UTAHGL_EXPORT void APIENTRY glLightModelfv(GLenum p, const GLfloat* v) { light_model(p, v, false); }
UTAHGL_EXPORT void APIENTRY glLightModeliv(GLenum p, const GLint* v) { light_model(p, v, false); }

UTAHGL_EXPORT void APIENTRY glMaterialf(GLenum f, GLenum p, GLfloat v) { material(f, p, &v, true); }
UTAHGL_EXPORT void APIENTRY glMateriali(GLenum f, GLenum p, GLint v) { material(f, p, &v, true); }
UTAHGL_EXPORT void APIENTRY glMaterialfv(GLenum f, GLenum p, const GLfloat* v) {
  material(f, p, v, false);
}
UTAHGL_EXPORT void APIENTRY glMaterialiv(GLenum f, GLenum p, const GLint* v) {
  material(f, p, v, false);
}
UTAHGL_EXPORT void APIENTRY glGetMaterialfv(GLenum f, GLenum p, GLfloat* v) {
  get_material(f, p, v);
}
UTAHGL_EXPORT void APIENTRY glGetMaterialiv(GLenum f, GLenum p, GLint* v) { get_material(f, p, v); }

UTAHGL_EXPORT void APIENTRY glColorMaterial(GLenum face, GLenum mode) {
  UTAHGL_LISTED(color_material, face, mode);
}

UTAHGL_EXPORT void APIENTRY glShadeModel(GLenum mode) { UTAHGL_LISTED(shade_model, mode); }
