// §2.14: lighting, materials, colour material and the shade model.
#include <glm/mat3x3.hpp>
#include <type_traits>

#include "api/entry.h"
#include "api/get_conversion.h"
#include "api/variants.h"
#include "state/color_material.h"

namespace utahgl::api {
namespace {

Light* light_of(Context& ctx, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return nullptr;
  return &ctx.lighting.light[light - GL_LIGHT0];
}

// Colour parameters given as integers map as signed colours (§2.14.2,
// table 2.9); everything else converts plainly.
template <typename T>
glm::vec4 as_color(const T* v) {
  return {normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3])};
}

bool valid_spot_cutoff(float c) { return (c >= 0.0f && c <= 90.0f) || c == 180.0f; }

template <typename T>
void light(GLenum name, GLenum pname, const T* v) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  Light* l = light_of(*ctx, name);
  if (reject(*ctx, !l || !v, GL_INVALID_ENUM)) return;
  const glm::mat4& mv = ctx->transform.modelview.top();
  const float s = plain(v[0]);
  switch (pname) {
    case GL_AMBIENT: l->ambient = as_color(v); break;
    case GL_DIFFUSE: l->diffuse = as_color(v); break;
    case GL_SPECULAR: l->specular = as_color(v); break;
    // §2.14.2: position and direction go to eye coordinates now, with the
    // modelview in force at this call.
    case GL_POSITION:
      l->position = mv * glm::vec4(plain(v[0]), plain(v[1]), plain(v[2]), plain(v[3]));
      break;
    case GL_SPOT_DIRECTION:
      l->spot_direction = glm::mat3(mv) * glm::vec3(plain(v[0]), plain(v[1]), plain(v[2]));
      break;
    case GL_SPOT_EXPONENT:
      if (reject(*ctx, !(s >= 0.0f && s <= 128.0f), GL_INVALID_VALUE)) return;
      l->spot_exponent = s;
      break;
    case GL_SPOT_CUTOFF:
      if (reject(*ctx, !valid_spot_cutoff(s), GL_INVALID_VALUE)) return;
      l->spot_cutoff = s;
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (reject(*ctx, !(s >= 0.0f), GL_INVALID_VALUE)) return;
      float* k = pname == GL_CONSTANT_ATTENUATION ? &l->constant_attenuation
                 : pname == GL_LINEAR_ATTENUATION ? &l->linear_attenuation
                                                  : &l->quadratic_attenuation;
      *k = s;
      break;
    }
    default: record_error(*ctx, GL_INVALID_ENUM); return;
  }
}

// The scalar forms take only the scalar parameters.
bool scalar_light_pname(GLenum p) {
  return p == GL_SPOT_EXPONENT || p == GL_SPOT_CUTOFF || p == GL_CONSTANT_ATTENUATION ||
         p == GL_LINEAR_ATTENUATION || p == GL_QUADRATIC_ATTENUATION;
}

template <typename T>
void light_scalar(GLenum name, GLenum pname, T param) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, !scalar_light_pname(pname), GL_INVALID_ENUM)) return;
  light(name, pname, &param);
}

template <typename T>
void light_model(GLenum pname, const T* v) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, !v, GL_INVALID_VALUE)) return;
  LightingState& l = ctx->lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: l.light_model_ambient = as_color(v); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: l.light_model_local_viewer = v[0] != 0; break;
    case GL_LIGHT_MODEL_TWO_SIDE: l.light_model_two_side = v[0] != 0; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto mode = static_cast<GLenum>(v[0]);
      const bool known = mode == GL_SINGLE_COLOR || mode == GL_SEPARATE_SPECULAR_COLOR;
      if (reject(*ctx, !known, GL_INVALID_ENUM)) return;
      l.light_model_color_control = mode;
      break;
    }
    default: record_error(*ctx, GL_INVALID_ENUM); return;
  }
}

template <typename T>
void light_model_scalar(GLenum pname, T param) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, pname == GL_LIGHT_MODEL_AMBIENT, GL_INVALID_ENUM)) return;
  light_model(pname, &param);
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

template <typename T>
bool set_material(Context& ctx, Material& m, GLenum pname, const T* v) {
  switch (pname) {
    case GL_AMBIENT: m.ambient = as_color(v); return true;
    case GL_DIFFUSE: m.diffuse = as_color(v); return true;
    case GL_SPECULAR: m.specular = as_color(v); return true;
    case GL_EMISSION: m.emission = as_color(v); return true;
    case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = as_color(v); return true;
    case GL_SHININESS: {
      const float s = plain(v[0]);
      if (reject(ctx, !(s >= 0.0f && s <= 128.0f), GL_INVALID_VALUE)) return false;
      m.shininess = s;
      return true;
    }
    case GL_COLOR_INDEXES: m.color_indexes = {plain(v[0]), plain(v[1]), plain(v[2])}; return true;
    default: record_error(ctx, GL_INVALID_ENUM); return false;
  }
}

// §2.6.3: Material is allowed between Begin and End and applies from the next
// vertex on; the batch keeps the materials at Begin and each change.
void note_change(VertexBatch& batch, const Materials& before) {
  if (batch.material_changes.empty()) batch.begin_materials = before;
}

void record_change(VertexBatch& batch, const Materials& after) {
  const auto next = static_cast<uint32_t>(batch.size());
  if (!batch.material_changes.empty() && batch.material_changes.back().first_vertex == next)
    batch.material_changes.back().materials = after;
  else
    batch.material_changes.push_back({next, after});
}

template <typename T>
void material(GLenum face, GLenum pname, const T* v) {
  UTAHGL_CONTEXT(ctx);
  if (reject(*ctx, !valid_face(face), GL_INVALID_ENUM)) return;
  if (reject(*ctx, !v, GL_INVALID_VALUE)) return;
  if (ctx->begin_end.inside) note_change(ctx->begin_end.batch, ctx->lighting.material);
  for (Face f : {kFront, kBack}) {
    if (!color_material_tracks_face(face, f)) continue;
    Material& m = ctx->lighting.material[f];
    Material scratch = m;
    if (!set_material(*ctx, scratch, pname, v)) return;
    keep_tracked(ctx->lighting, f, m, scratch);
    m = scratch;
  }
  if (ctx->begin_end.inside) record_change(ctx->begin_end.batch, ctx->lighting.material);
}

template <typename T>
void material_scalar(GLenum face, GLenum pname, T param) {
  UTAHGL_CONTEXT(ctx);
  if (reject(*ctx, pname != GL_SHININESS, GL_INVALID_ENUM)) return;
  material(face, pname, &param);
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
}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glLightf(GLenum l, GLenum p, GLfloat v) { light_scalar(l, p, v); }
UTAHGL_EXPORT void APIENTRY glLighti(GLenum l, GLenum p, GLint v) { light_scalar(l, p, v); }
UTAHGL_EXPORT void APIENTRY glLightfv(GLenum l, GLenum p, const GLfloat* v) { light(l, p, v); }
UTAHGL_EXPORT void APIENTRY glLightiv(GLenum l, GLenum p, const GLint* v) { light(l, p, v); }
UTAHGL_EXPORT void APIENTRY glGetLightfv(GLenum l, GLenum p, GLfloat* v) { get_light(l, p, v); }
UTAHGL_EXPORT void APIENTRY glGetLightiv(GLenum l, GLenum p, GLint* v) { get_light(l, p, v); }

UTAHGL_EXPORT void APIENTRY glLightModelf(GLenum p, GLfloat v) { light_model_scalar(p, v); }
UTAHGL_EXPORT void APIENTRY glLightModeli(GLenum p, GLint v) { light_model_scalar(p, v); }
UTAHGL_EXPORT void APIENTRY glLightModelfv(GLenum p, const GLfloat* v) { light_model(p, v); }
UTAHGL_EXPORT void APIENTRY glLightModeliv(GLenum p, const GLint* v) { light_model(p, v); }

UTAHGL_EXPORT void APIENTRY glMaterialf(GLenum f, GLenum p, GLfloat v) { material_scalar(f, p, v); }
UTAHGL_EXPORT void APIENTRY glMateriali(GLenum f, GLenum p, GLint v) { material_scalar(f, p, v); }
UTAHGL_EXPORT void APIENTRY glMaterialfv(GLenum f, GLenum p, const GLfloat* v) {
  material(f, p, v);
}
UTAHGL_EXPORT void APIENTRY glMaterialiv(GLenum f, GLenum p, const GLint* v) { material(f, p, v); }
UTAHGL_EXPORT void APIENTRY glGetMaterialfv(GLenum f, GLenum p, GLfloat* v) {
  get_material(f, p, v);
}
UTAHGL_EXPORT void APIENTRY glGetMaterialiv(GLenum f, GLenum p, GLint* v) { get_material(f, p, v); }

UTAHGL_EXPORT void APIENTRY glColorMaterial(GLenum face, GLenum mode) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  const bool known_mode = mode == GL_EMISSION || mode == GL_AMBIENT || mode == GL_DIFFUSE ||
                          mode == GL_SPECULAR || mode == GL_AMBIENT_AND_DIFFUSE;
  if (reject(*ctx, !valid_face(face) || !known_mode, GL_INVALID_ENUM)) return;
  LightingState& l = ctx->lighting;
  l.color_material_face = face;
  l.color_material_parameter = mode;
  if (l.color_material) apply_color_material(l, ctx->current.color);
}

UTAHGL_EXPORT void APIENTRY glShadeModel(GLenum mode) {
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  if (reject(*ctx, mode != GL_FLAT && mode != GL_SMOOTH, GL_INVALID_ENUM)) return;
  ctx->lighting.shade_model = mode;
}
