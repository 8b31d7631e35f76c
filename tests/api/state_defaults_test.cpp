// Initial state of a fresh context, as the GL 1.5 state tables give it (§6.2,
// tables 6.5-6.31), and the glGet type conversions of §6.1.2.
#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiStateDefaults = GLTest;

std::vector<float> Floats(std::initializer_list<float> v) { return v; }

std::vector<float> LightParam(GLenum light, GLenum pname, int n) {
  std::vector<float> v(n, -12345.0f);
  glGetLightfv(light, pname, v.data());
  return v;
}

std::vector<float> MaterialParam(GLenum face, GLenum pname, int n) {
  std::vector<float> v(n, -12345.0f);
  glGetMaterialfv(face, pname, v.data());
  return v;
}

const Mat16 kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// Table 6.5: current values.
TEST_F(ApiStateDefaults, CurrentValues) {
  EXPECT_EQ(GetFloats(GL_CURRENT_COLOR, 4), Floats({1, 1, 1, 1}));
  EXPECT_EQ(GetFloats(GL_CURRENT_NORMAL, 3), Floats({0, 0, 1}));
  EXPECT_EQ(GetFloats(GL_CURRENT_TEXTURE_COORDS, 4), Floats({0, 0, 0, 1}));
  EXPECT_EQ(GetFloats(GL_CURRENT_INDEX, 1), Floats({1}));
  GLboolean edge = GL_FALSE;
  glGetBooleanv(GL_EDGE_FLAG, &edge);
  EXPECT_EQ(edge, GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.8: transformation state.
TEST_F(ApiStateDefaults, MatrixModeAndStacks) {
  EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(GetMatrix(GL_MODELVIEW_MATRIX), kIdentity);
  EXPECT_EQ(GetMatrix(GL_PROJECTION_MATRIX), kIdentity);
  EXPECT_EQ(GetMatrix(GL_TEXTURE_MATRIX), kIdentity);
  EXPECT_EQ(GetMatrix(GL_TRANSPOSE_MODELVIEW_MATRIX), kIdentity);
  EXPECT_EQ(GetMatrix(GL_TRANSPOSE_PROJECTION_MATRIX), kIdentity);
  EXPECT_EQ(GetMatrix(GL_TRANSPOSE_TEXTURE_MATRIX), kIdentity);
  EXPECT_EQ(GetInt(GL_MODELVIEW_STACK_DEPTH), 1);
  EXPECT_EQ(GetInt(GL_PROJECTION_STACK_DEPTH), 1);
  EXPECT_EQ(GetInt(GL_TEXTURE_STACK_DEPTH), 1);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.11.1: the viewport is the whole window when the context is first made
// current; table 6.8: depth range (0, 1).
TEST_F(ApiStateDefaults, ViewportAndDepthRange) {
  EXPECT_EQ(GetInts(GL_VIEWPORT, 4), (std::vector<GLint>{0, 0, kWidth, kHeight}));
  EXPECT_EQ(GetFloats(GL_DEPTH_RANGE, 2), Floats({0, 1}));
  GLboolean b[2] = {GL_TRUE, GL_TRUE};
  glGetBooleanv(GL_DEPTH_RANGE, b);
  EXPECT_EQ(b[0], GL_FALSE);
  EXPECT_EQ(b[1], GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.10: colouring and lighting.
TEST_F(ApiStateDefaults, Lighting) {
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_COLOR_MATERIAL), GL_FALSE);
  EXPECT_EQ(GetFloats(GL_LIGHT_MODEL_AMBIENT, 4), Floats({0.2f, 0.2f, 0.2f, 1.0f}));
  EXPECT_EQ(GetInt(GL_LIGHT_MODEL_LOCAL_VIEWER), GL_FALSE);
  EXPECT_EQ(GetInt(GL_LIGHT_MODEL_TWO_SIDE), GL_FALSE);
  EXPECT_EQ(GetInt(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SINGLE_COLOR);
  EXPECT_EQ(GetInt(GL_COLOR_MATERIAL_FACE), GL_FRONT_AND_BACK);
  EXPECT_EQ(GetInt(GL_COLOR_MATERIAL_PARAMETER), GL_AMBIENT_AND_DIFFUSE);
  EXPECT_GE(GetInt(GL_MAX_LIGHTS), 8);  // table 6.28: at least 8
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.11: light 0 is white, lights 1-7 black; all other light parameters alike.
TEST_F(ApiStateDefaults, Lights) {
  for (int i = 0; i < 8; ++i) {
    SCOPED_TRACE("GL_LIGHT" + std::to_string(i));
    const GLenum l = GL_LIGHT0 + i;
    const float on = i == 0 ? 1.0f : 0.0f;
    EXPECT_EQ(glIsEnabled(l), GL_FALSE);
    EXPECT_EQ(LightParam(l, GL_AMBIENT, 4), Floats({0, 0, 0, 1}));
    EXPECT_EQ(LightParam(l, GL_DIFFUSE, 4), Floats({on, on, on, 1}));
    EXPECT_EQ(LightParam(l, GL_SPECULAR, 4), Floats({on, on, on, 1}));
    EXPECT_EQ(LightParam(l, GL_POSITION, 4), Floats({0, 0, 1, 0}));
    EXPECT_EQ(LightParam(l, GL_SPOT_DIRECTION, 3), Floats({0, 0, -1}));
    EXPECT_EQ(LightParam(l, GL_SPOT_EXPONENT, 1), Floats({0}));
    EXPECT_EQ(LightParam(l, GL_SPOT_CUTOFF, 1), Floats({180}));
    EXPECT_EQ(LightParam(l, GL_CONSTANT_ATTENUATION, 1), Floats({1}));
    EXPECT_EQ(LightParam(l, GL_LINEAR_ATTENUATION, 1), Floats({0}));
    EXPECT_EQ(LightParam(l, GL_QUADRATIC_ATTENUATION, 1), Floats({0}));
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.10: material parameters, both faces.
TEST_F(ApiStateDefaults, Materials) {
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    SCOPED_TRACE(face == GL_FRONT ? "GL_FRONT" : "GL_BACK");
    EXPECT_EQ(MaterialParam(face, GL_AMBIENT, 4), Floats({0.2f, 0.2f, 0.2f, 1.0f}));
    EXPECT_EQ(MaterialParam(face, GL_DIFFUSE, 4), Floats({0.8f, 0.8f, 0.8f, 1.0f}));
    EXPECT_EQ(MaterialParam(face, GL_SPECULAR, 4), Floats({0, 0, 0, 1}));
    EXPECT_EQ(MaterialParam(face, GL_EMISSION, 4), Floats({0, 0, 0, 1}));
    EXPECT_EQ(MaterialParam(face, GL_SHININESS, 1), Floats({0}));
    EXPECT_EQ(MaterialParam(face, GL_COLOR_INDEXES, 3), Floats({0, 1, 1}));
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.12: polygons; table 6.16-6.17: depth and colour buffer control.
TEST_F(ApiStateDefaults, RasterAndFramebufferControl) {
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_FALSE);
  EXPECT_EQ(GetInt(GL_CULL_FACE_MODE), GL_BACK);
  EXPECT_EQ(GetInt(GL_FRONT_FACE), GL_CCW);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  EXPECT_EQ(GetInt(GL_DEPTH_FUNC), GL_LESS);
  EXPECT_EQ(GetInt(GL_DEPTH_WRITEMASK), GL_TRUE);
  EXPECT_EQ(GetFloats(GL_DEPTH_CLEAR_VALUE, 1), Floats({1}));
  EXPECT_EQ(GetFloats(GL_COLOR_CLEAR_VALUE, 4), Floats({0, 0, 0, 0}));
  GLboolean mask[4] = {GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE};
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  for (GLboolean m : mask) EXPECT_EQ(m, GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.18-6.19: pixel storage modes.
TEST_F(ApiStateDefaults, PixelStore) {
  EXPECT_EQ(GetInt(GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(GetInt(GL_UNPACK_ALIGNMENT), 4);
  for (GLenum p :
       {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES,
        GL_PACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
        GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES,
        GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES}) {
    EXPECT_EQ(GetInt(p), 0) << "pname 0x" << std::hex << p;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.25: hints.
TEST_F(ApiStateDefaults, Hints) {
  for (GLenum h : {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                   GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT}) {
    EXPECT_EQ(GetInt(h), GL_DONT_CARE) << "hint 0x" << std::hex << h;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.28: implementation limits; the minimums are the spec's.
TEST_F(ApiStateDefaults, Limits) {
  EXPECT_GE(GetInt(GL_MAX_MODELVIEW_STACK_DEPTH), 32);
  EXPECT_GE(GetInt(GL_MAX_PROJECTION_STACK_DEPTH), 2);
  EXPECT_GE(GetInt(GL_MAX_TEXTURE_STACK_DEPTH), 2);
  const std::vector<GLint> dims = GetInts(GL_MAX_VIEWPORT_DIMS, 2);
  EXPECT_GE(dims[0], kWidth);
  EXPECT_GE(dims[1], kHeight);
  EXPECT_EQ(GetInt(GL_RED_BITS), 8);
  EXPECT_EQ(GetInt(GL_GREEN_BITS), 8);
  EXPECT_EQ(GetInt(GL_BLUE_BITS), 8);
  EXPECT_EQ(GetInt(GL_ALPHA_BITS), 8);
  EXPECT_GE(GetInt(GL_DEPTH_BITS), 24);  // requested 24
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// glIsEnabled of every capability the state of this implementation holds: all
// start FALSE except DITHER (table 6.17).
TEST_F(ApiStateDefaults, CapabilitiesOff) {
  const GLenum caps[] = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3,
                         GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_NORMALIZE,
                         GL_RESCALE_NORMAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_STENCIL_TEST,
                         // Table 6.19 and 6.16, of the active unit (TextureState.UnitDefaults: all)
                         GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
                         GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
  for (GLenum cap : caps) {
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE) << "cap 0x" << std::hex << cap;
    GLboolean b = GL_TRUE;
    glGetBooleanv(cap, &b);  // §6.1.1: capabilities are queryable with Get too
    EXPECT_EQ(b, GL_FALSE) << "cap 0x" << std::hex << cap;
  }
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Tables 6.6-6.7: vertex arrays are disabled, queryable with glIsEnabled (and glGet) but
// client state (§2.8; glEnable of them is Mesa's leniency: tests/api/leniency_test.cpp).
TEST_F(ApiStateDefaults, VertexArrays) {
  for (GLenum a : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                   GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY}) {
    EXPECT_EQ(glIsEnabled(a), GL_FALSE);
    EXPECT_EQ(GetInt(a), 0);
    EXPECT_GL_ERROR(GL_NO_ERROR);
  }
  // Sizes, types and strides: ApiArrays.Defaults.
}

// §6.1.2: GetIntegerv maps a colour linearly, 1.0 to the most positive integer
// and -1.0 to the most negative; current colours are kept unclamped (§2.7).
TEST_F(ApiStateDefaults, GetIntegervMapsColoursLinearly) {
  glColor4f(1.0f, -1.0f, 0.5f, 0.0f);
  const std::vector<GLint> c = GetInts(GL_CURRENT_COLOR, 4);
  EXPECT_EQ(c[0], INT_MAX);
  EXPECT_EQ(c[1], INT_MIN);
  // (2^32 - 1) * 0.5 - 1) / 2 = 1073741823.25; either neighbour is a faithful mapping.
  EXPECT_NEAR(c[2], 1073741823.25, 1.0);
  EXPECT_NEAR(c[3], 0.0, 1.0);
  // Depth values map the same way: (0, 1) -> (0 or -1 rounding, INT_MAX).
  const std::vector<GLint> d = GetInts(GL_DEPTH_RANGE, 2);
  EXPECT_NEAR(d[0], 0.0, 1.0);
  EXPECT_EQ(d[1], INT_MAX);
  const std::vector<GLint> clear = GetInts(GL_DEPTH_CLEAR_VALUE, 1);
  EXPECT_EQ(clear[0], INT_MAX);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.2: other floating-point state is rounded to the nearest integer.
TEST_F(ApiStateDefaults, GetIntegervRoundsOtherFloats) {
  glScalef(2.6f, -2.4f, 0.4f);
  const std::vector<GLint> m = GetInts(GL_MODELVIEW_MATRIX, 16);
  EXPECT_EQ(m[0], 3);
  EXPECT_EQ(m[5], -2);
  EXPECT_EQ(m[10], 0);
  EXPECT_EQ(m[15], 1);
  EXPECT_EQ(m[1], 0);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.7f);
  GLint e = 0;
  glGetLightiv(GL_LIGHT0, GL_SPOT_EXPONENT, &e);
  EXPECT_EQ(e, 11);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.2: GetBooleanv gives FALSE for zero and TRUE otherwise; booleans read
// as numbers are 0 and 1.
TEST_F(ApiStateDefaults, GetBooleanvAndBooleansAsNumbers) {
  glColor4f(0.5f, 0.0f, -0.25f, 1.0f);
  GLboolean b[4] = {2, 2, 2, 2};
  glGetBooleanv(GL_CURRENT_COLOR, b);
  EXPECT_EQ(b[0], GL_TRUE);
  EXPECT_EQ(b[1], GL_FALSE);
  EXPECT_EQ(b[2], GL_TRUE);
  EXPECT_EQ(b[3], GL_TRUE);
  GLboolean mode = GL_FALSE;
  glGetBooleanv(GL_MATRIX_MODE, &mode);  // a non-zero enum
  EXPECT_EQ(mode, GL_TRUE);
  EXPECT_EQ(GetFloats(GL_DEPTH_WRITEMASK, 1), Floats({1}));
  EXPECT_EQ(GetInt(GL_DITHER), 1);
  double d = -1.0;
  glGetDoublev(GL_LIGHTING, &d);
  EXPECT_EQ(d, 0.0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.2: GetDoublev and GetFloatv return floating-point state as it is stored.
TEST_F(ApiStateDefaults, GetDoublevAndFloatv) {
  glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
  double c[4] = {0, 0, 0, 0};
  glGetDoublev(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 0.25);
  EXPECT_EQ(c[1], 0.5);
  EXPECT_EQ(c[2], 0.75);
  EXPECT_EQ(c[3], 0.125);
  double vp[4] = {0, 0, 0, 0};
  glGetDoublev(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], static_cast<double>(kWidth));
  EXPECT_EQ(vp[3], static_cast<double>(kHeight));
  EXPECT_EQ(GetFloats(GL_MATRIX_MODE, 1), Floats({static_cast<float>(GL_MODELVIEW)}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.7: glNormal with integer components maps them to [-1, 1] (table 2.9:
// (2c + 1) / (2^b - 1)), and the query returns the mapped value.
TEST_F(ApiStateDefaults, NormalFromIntegersIsMapped) {
  glNormal3b(127, -128, 0);
  const std::vector<float> n = GetFloats(GL_CURRENT_NORMAL, 3);
  EXPECT_FLOAT_EQ(n[0], 1.0f);
  EXPECT_FLOAT_EQ(n[1], -1.0f);
  EXPECT_FLOAT_EQ(n[2], 1.0f / 255.0f);
  glColor3ub(255, 0, 51);
  const std::vector<float> c = GetFloats(GL_CURRENT_COLOR, 4);
  EXPECT_FLOAT_EQ(c[0], 1.0f);
  EXPECT_FLOAT_EQ(c[1], 0.0f);
  EXPECT_FLOAT_EQ(c[2], 0.2f);
  EXPECT_FLOAT_EQ(c[3], 1.0f);  // §2.7: Color3 sets alpha to 1
  glTexCoord2f(0.5f, 0.25f);
  EXPECT_EQ(GetFloats(GL_CURRENT_TEXTURE_COORDS, 4), Floats({0.5f, 0.25f, 0, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test
