// §3.2.1: multisampling's one command (the enables are capabilities.inc's).
#include <algorithm>

#include "api/lists.h"

namespace utahgl::api {

void exec_sample_coverage(Context& ctx, float value, bool invert) {
  UTAHGL_OUTSIDE_BEGIN_END(ctx);
  // Clamped to [0, 1]; NaN, which no clamp orders, counts as 0.
  ctx.multisample.sample_coverage_value = value > 0.0f ? std::min(value, 1.0f) : 0.0f;
  ctx.multisample.sample_coverage_invert = invert;
}

}  // namespace utahgl::api

using namespace utahgl;
using namespace utahgl::api;

UTAHGL_EXPORT void APIENTRY glSampleCoverage(GLfloat value, GLboolean invert) {
  UTAHGL_LISTED(sample_coverage, value, invert != GL_FALSE);
}
