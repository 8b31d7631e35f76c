// §3.10 fog: glFog{if}[v] and, §2.7 (1.4), the current fog coordinate.
#include "api/lists.h"
#include "api/variants.h"

namespace utahgl::api {
namespace {

// The parameters as the command reads them, once: FOG_COLOR given as
// integers maps as a signed colour (§2.7, table 2.9); a scalar form has one
// value, converted plainly (the colour of Mesa's leniency, as Mesa converts it).
template <typename T>
glm::vec4 fog_params(GLenum pname, const T* v, bool scalar) {
  glm::vec4 p(0.0f);
  const bool color = pname == GL_FOG_COLOR && !scalar;
  const int n = color ? 4 : 1;
  for (int i = 0; i < n; ++i) p[i] = color ? normalized(v[i]) : plain(v[i]);
  return p;
}

template <typename T>
void fog(GLenum pname, const T* v, bool scalar) {
  if (v) UTAHGL_LISTED(fog, pname, fog_params(pname, v, scalar), scalar);
}

bool is_fog_mode(GLenum mode) { return mode == GL_LINEAR || mode == GL_EXP || mode == GL_EXP2; }

}  // namespace

void exec_fog(Context& ctx, GLenum pname, const glm::vec4& v, bool scalar) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  const bool vector = pname == GL_FOG_COLOR;
  if (reject(ctx, scalar && vector && !lenient(ctx, Leniency::kScalarFog), GL_INVALID_ENUM)) return;
  FogState& f = ctx.fog;
  const float s = v[0];
  switch (pname) {
    case GL_FOG_MODE:
      if (reject(ctx, !is_fog_mode(static_cast<GLenum>(s)), GL_INVALID_ENUM)) return;
      f.fog_mode = static_cast<GLenum>(s);
      break;
    case GL_FOG_DENSITY:
      if (reject(ctx, s < 0.0f, GL_INVALID_VALUE)) return;
      f.fog_density = s;
      break;
    case GL_FOG_START: f.fog_start = s; break;
    case GL_FOG_END: f.fog_end = s; break;
    case GL_FOG_INDEX: f.fog_index = s; break;
    case GL_FOG_COLOR:
      f.fog_color = {clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])};
      break;
    case GL_FOG_COORDINATE_SOURCE: {
      const auto source = static_cast<GLenum>(s);
      const bool known = source == GL_FOG_COORDINATE || source == GL_FRAGMENT_DEPTH;
      if (reject(ctx, !known, GL_INVALID_ENUM)) return;
      f.fog_coordinate_source = source;
      break;
    }
    default: record_error(ctx, GL_INVALID_ENUM); return;
  }
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glFogf(GLenum p, GLfloat v) { fog(p, &v, true); }
UTAHGL_EXPORT void APIENTRY glFogi(GLenum p, GLint v) { fog(p, &v, true); }
UTAHGL_EXPORT void APIENTRY glFogfv(GLenum p, const GLfloat* v) { fog(p, v, false); }
UTAHGL_EXPORT void APIENTRY glFogiv(GLenum p, const GLint* v) { fog(p, v, false); }

// §2.7: allowed between Begin and End; the next vertex takes it.
UTAHGL_EXPORT void APIENTRY glFogCoordf(GLfloat c) { UTAHGL_LISTED(fog_coord, c); }
UTAHGL_EXPORT void APIENTRY glFogCoordd(GLdouble c) {
  UTAHGL_LISTED(fog_coord, static_cast<float>(c));
}
UTAHGL_EXPORT void APIENTRY glFogCoordfv(const GLfloat* c) {
  if (c) UTAHGL_LISTED(fog_coord, c[0]);
}
UTAHGL_EXPORT void APIENTRY glFogCoorddv(const GLdouble* c) {
  if (c) UTAHGL_LISTED(fog_coord, static_cast<float>(c[0]));
}
