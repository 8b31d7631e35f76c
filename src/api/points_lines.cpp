// §3.3-3.4: point size and point parameters, line width and stipple.
#include <algorithm>

#include "api/lists.h"

namespace utahgl::api {
namespace {

// §3.3: the attenuation takes three values, so only the vector forms name it.
int point_parameter_count(GLenum pname) { return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1; }

template <typename T>
glm::vec3 point_parameters(GLenum pname, const T* v, bool scalar) {
  glm::vec3 p(0.0f);
  const int n = scalar ? 1 : point_parameter_count(pname);
  for (int i = 0; i < n; ++i) p[i] = static_cast<float>(v[i]);
  return p;
}

template <typename T>
void point_parameter(GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(point_parameter, pname, point_parameters(pname, v, scalar), scalar);
  UTAHGL_CONTEXT_OUTSIDE_BEGIN_END(ctx);
  record_error(*ctx, GL_INVALID_VALUE);
}

}  // namespace

void exec_point_size(Context& ctx, float size) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !(size > 0.0f), GL_INVALID_VALUE)) return;  // also NaN
  ctx.point.point_size = size;
}

void exec_point_parameter(Context& ctx, GLenum pname, const glm::vec3& v, bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  PointState& p = ctx.point;
  float* size = nullptr;
  switch (pname) {
    case GL_POINT_SIZE_MIN: size = &p.point_size_min; break;
    case GL_POINT_SIZE_MAX: size = &p.point_size_max; break;
    case GL_POINT_FADE_THRESHOLD_SIZE: size = &p.point_fade_threshold_size; break;
    case GL_POINT_DISTANCE_ATTENUATION:
      if (reject(ctx, scalar && !lenient(ctx, Leniency::kScalarPointParameter), GL_INVALID_ENUM))
        return;
      p.point_distance_attenuation = v;
      return;
    default: record_error(ctx, GL_INVALID_ENUM); return;
  }
  // §3.3: sizes are never negative.
  if (reject(ctx, !(v[0] >= 0.0f), GL_INVALID_VALUE)) return;
  *size = v[0];
}

void exec_line_width(Context& ctx, float width) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  if (reject(ctx, !(width > 0.0f), GL_INVALID_VALUE)) return;  // also NaN
  ctx.line.line_width = width;
}

// §3.4.2: the factor is clamped to [1, 256].
void exec_line_stipple(Context& ctx, GLint factor, GLushort pattern) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  ctx.line.line_stipple_repeat = std::clamp(factor, 1, 256);
  ctx.line.line_stipple_pattern = pattern;
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glPointSize(GLfloat size) { UTAHGL_LISTED(point_size, size); }
UTAHGL_EXPORT void APIENTRY glPointParameterf(GLenum p, GLfloat v) { point_parameter(p, &v, true); }
UTAHGL_EXPORT void APIENTRY glPointParameteri(GLenum p, GLint v) { point_parameter(p, &v, true); }
UTAHGL_EXPORT void APIENTRY glPointParameterfv(GLenum p, const GLfloat* v) {
  point_parameter(p, v, false);
}
UTAHGL_EXPORT void APIENTRY glPointParameteriv(GLenum p, const GLint* v) {
  point_parameter(p, v, false);
}
UTAHGL_EXPORT void APIENTRY glLineWidth(GLfloat width) { UTAHGL_LISTED(line_width, width); }
UTAHGL_EXPORT void APIENTRY glLineStipple(GLint factor, GLushort pattern) {
  UTAHGL_LISTED(line_stipple, factor, pattern);
}
