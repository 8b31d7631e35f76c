// §3.8.4, §3.8.12-3.8.13, §2.11.4, §2.7 and tables 6.19-6.22 through the public
// API: texture objects, parameters, environments, coordinate generation and
// units; their defaults, errors, sharing, attribute groups and display lists.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <climits>
#include <functional>
#include <string>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using TextureState = GLTest;

constexpr GLenum kTargets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
constexpr GLenum kBindings[] = {GL_TEXTURE_BINDING_1D, GL_TEXTURE_BINDING_2D, GL_TEXTURE_BINDING_3D,
                                GL_TEXTURE_BINDING_CUBE_MAP};
constexpr GLenum kCoords[] = {GL_S, GL_T, GL_R, GL_Q};
constexpr GLenum kGenEnables[] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                  GL_TEXTURE_GEN_Q};

std::vector<float> TexParameter(GLenum target, GLenum pname, int n = 1) {
  std::vector<float> v(n, -12345.0f);
  glGetTexParameterfv(target, pname, v.data());
  return v;
}

GLint TexParameterInt(GLenum target, GLenum pname) {
  GLint v = -12345;
  glGetTexParameteriv(target, pname, &v);
  return v;
}

std::vector<float> TexEnv(GLenum pname, int n = 1, GLenum target = GL_TEXTURE_ENV) {
  std::vector<float> v(n, -12345.0f);
  glGetTexEnvfv(target, pname, v.data());
  return v;
}

GLint TexEnvInt(GLenum pname) {
  GLint v = -12345;
  glGetTexEnviv(GL_TEXTURE_ENV, pname, &v);
  return v;
}

std::vector<double> TexGen(GLenum coord, GLenum pname, int n = 4) {
  std::vector<double> v(n, -12345.0);
  glGetTexGendv(coord, pname, v.data());
  return v;
}

GLint TexGenMode(GLenum coord) {
  GLint v = -12345;
  glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &v);
  return v;
}

using Floats = std::vector<float>;
using Doubles = std::vector<double>;

// Table 6.20-6.22: every parameter of the default objects.
TEST_F(TextureState, ParameterDefaults) {
  for (GLenum target : kTargets) {
    SCOPED_TRACE(target);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_MAG_FILTER), GL_LINEAR);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_WRAP_S), GL_REPEAT);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_WRAP_T), GL_REPEAT);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_WRAP_R), GL_REPEAT);
    EXPECT_EQ(TexParameter(target, GL_TEXTURE_BORDER_COLOR, 4), Floats({0, 0, 0, 0}));
    EXPECT_EQ(TexParameter(target, GL_TEXTURE_PRIORITY), Floats({1}));
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_RESIDENT), GL_TRUE);
    EXPECT_EQ(TexParameter(target, GL_TEXTURE_MIN_LOD), Floats({-1000}));
    EXPECT_EQ(TexParameter(target, GL_TEXTURE_MAX_LOD), Floats({1000}));
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_MIN_LOD), -1000);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_BASE_LEVEL), 0);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_MAX_LEVEL), 1000);
    EXPECT_EQ(TexParameter(target, GL_TEXTURE_LOD_BIAS), Floats({0}));
    EXPECT_EQ(TexParameterInt(target, GL_DEPTH_TEXTURE_MODE), GL_LUMINANCE);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_COMPARE_MODE), GL_NONE);
    EXPECT_EQ(TexParameterInt(target, GL_TEXTURE_COMPARE_FUNC), GL_LEQUAL);
    EXPECT_EQ(TexParameterInt(target, GL_GENERATE_MIPMAP), GL_FALSE);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.19: every unit starts disabled, bound to the defaults, with MODULATE.
TEST_F(TextureState, UnitDefaults) {
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
  EXPECT_EQ(GetInt(GL_MAX_TEXTURE_UNITS), 4);
  EXPECT_EQ(GetInt(GL_MAX_TEXTURE_SIZE), 4096);
  EXPECT_EQ(GetInt(GL_MAX_3D_TEXTURE_SIZE), 256);
  EXPECT_EQ(GetInt(GL_MAX_CUBE_MAP_TEXTURE_SIZE), 4096);
  EXPECT_EQ(GetFloats(GL_MAX_TEXTURE_LOD_BIAS, 1), Floats({16}));
  EXPECT_EQ(GetInt(GL_NUM_COMPRESSED_TEXTURE_FORMATS), 0);
  EXPECT_EQ(GetInts(GL_COMPRESSED_TEXTURE_FORMATS, 1), std::vector<GLint>({-12345}));  // none
  for (int u = 0; u < 4; ++u) {
    SCOPED_TRACE(u);
    glActiveTexture(GL_TEXTURE0 + u);
    EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE0 + u);
    for (GLenum b : kBindings) EXPECT_EQ(GetInt(b), 0);
    for (GLenum t : kTargets) EXPECT_EQ(glIsEnabled(t), GL_FALSE);
    for (GLenum g : kGenEnables) EXPECT_EQ(glIsEnabled(g), GL_FALSE);
    EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
    EXPECT_EQ(TexEnv(GL_TEXTURE_ENV_COLOR, 4), Floats({0, 0, 0, 0}));
    EXPECT_EQ(TexEnvInt(GL_COMBINE_RGB), GL_MODULATE);
    EXPECT_EQ(TexEnvInt(GL_COMBINE_ALPHA), GL_MODULATE);
    EXPECT_EQ(TexEnvInt(GL_SOURCE0_RGB), GL_TEXTURE);
    EXPECT_EQ(TexEnvInt(GL_SOURCE1_RGB), GL_PREVIOUS);
    EXPECT_EQ(TexEnvInt(GL_SOURCE2_RGB), GL_CONSTANT);
    EXPECT_EQ(TexEnvInt(GL_SOURCE0_ALPHA), GL_TEXTURE);
    EXPECT_EQ(TexEnvInt(GL_SOURCE1_ALPHA), GL_PREVIOUS);
    EXPECT_EQ(TexEnvInt(GL_SOURCE2_ALPHA), GL_CONSTANT);
    EXPECT_EQ(TexEnvInt(GL_OPERAND0_RGB), GL_SRC_COLOR);
    EXPECT_EQ(TexEnvInt(GL_OPERAND1_RGB), GL_SRC_COLOR);
    EXPECT_EQ(TexEnvInt(GL_OPERAND2_RGB), GL_SRC_ALPHA);
    EXPECT_EQ(TexEnvInt(GL_OPERAND0_ALPHA), GL_SRC_ALPHA);
    EXPECT_EQ(TexEnvInt(GL_OPERAND1_ALPHA), GL_SRC_ALPHA);
    EXPECT_EQ(TexEnvInt(GL_OPERAND2_ALPHA), GL_SRC_ALPHA);
    EXPECT_EQ(TexEnv(GL_RGB_SCALE), Floats({1}));
    EXPECT_EQ(TexEnv(GL_ALPHA_SCALE), Floats({1}));
    EXPECT_EQ(TexEnv(GL_TEXTURE_LOD_BIAS, 1, GL_TEXTURE_FILTER_CONTROL), Floats({0}));
    // Table 6.16: EYE_LINEAR everywhere; s and t planes (1 0 0 0) and (0 1 0 0).
    for (GLenum c : kCoords) EXPECT_EQ(TexGenMode(c), GL_EYE_LINEAR);
    for (GLenum pname : {GL_OBJECT_PLANE, GL_EYE_PLANE}) {
      EXPECT_EQ(TexGen(GL_S, pname), Doubles({1, 0, 0, 0}));
      EXPECT_EQ(TexGen(GL_T, pname), Doubles({0, 1, 0, 0}));
      EXPECT_EQ(TexGen(GL_R, pname), Doubles({0, 0, 0, 0}));
      EXPECT_EQ(TexGen(GL_Q, pname), Doubles({0, 0, 0, 0}));
    }
    EXPECT_EQ(GetInt(GL_TEXTURE_STACK_DEPTH), 1);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TextureState, ParametersAreSetAndClamped) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
  const float border[4] = {2.0f, -1.0f, 0.5f, 0.25f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1.5f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.5f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 3.5f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 100.0f);  // clamped only when used
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NOTEQUAL);  // 1.5: any function
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_NEAREST);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S), GL_CLAMP);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T), GL_MIRRORED_REPEAT);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R), GL_CLAMP_TO_BORDER);
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 4), Floats({1, 0, 0.5f, 0.25f}));
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY), Floats({1}));
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD), Floats({-2.5f}));
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD), Floats({3.5f}));
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD), 4);  // rounded (§6.1.2)
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL), 2);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL), 5);
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS), Floats({100}));
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE), GL_INTENSITY);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE), GL_COMPARE_R_TO_TEXTURE);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC), GL_NOTEQUAL);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_GENERATE_MIPMAP), GL_TRUE);
  // Other targets' objects are untouched.
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S), GL_REPEAT);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  // §6.1.2: the border colour as integers maps linearly; 1.0 is the largest integer.
  GLint b[4] = {0, 0, 0, 0};
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, b);
  EXPECT_EQ(b[0], INT_MAX);
  EXPECT_EQ(b[1], 0);
  // §3.8.4: an integer border colour converts as a signed colour (table 2.9).
  const GLint ib[4] = {INT_MAX, 0, INT_MAX, -INT_MAX - 1};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, ib);
  const Floats got = TexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 4);
  EXPECT_FLOAT_EQ(got[0], 1.0f);
  EXPECT_NEAR(got[1], 0.0f, 1e-6f);  // (2 * 0 + 1) / (2^32 - 1)
  EXPECT_FLOAT_EQ(got[2], 1.0f);
  EXPECT_FLOAT_EQ(got[3], 0.0f);  // -1 clamped to 0
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TextureState, EveryWrapModeOnEveryTarget) {
  for (GLenum target : kTargets) {
    for (GLenum wrap :
         {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_REPEAT}) {
      for (GLenum pname : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
        glTexParameteri(target, pname, wrap);
        EXPECT_EQ(TexParameterInt(target, pname), static_cast<GLint>(wrap));
      }
    }
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Every parameter's bad values, and each error leaves the state as it was.
TEST_F(TextureState, ParameterErrors) {
  struct Case {
    GLenum pname;
    GLint value;
    GLenum error;
  };
  const Case cases[] = {
      {GL_TEXTURE_MIN_FILTER, GL_REPEAT, GL_INVALID_ENUM},
      {GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR, GL_INVALID_ENUM},
      {GL_TEXTURE_WRAP_S, GL_LINEAR, GL_INVALID_ENUM},
      {GL_TEXTURE_WRAP_T, GL_NEAREST, GL_INVALID_ENUM},
      {GL_TEXTURE_WRAP_R, 0, GL_INVALID_ENUM},
      {GL_TEXTURE_BASE_LEVEL, -1, GL_INVALID_VALUE},
      {GL_TEXTURE_MAX_LEVEL, -1, GL_INVALID_VALUE},
      {GL_DEPTH_TEXTURE_MODE, GL_RGBA, GL_INVALID_ENUM},
      {GL_TEXTURE_COMPARE_MODE, GL_LEQUAL, GL_INVALID_ENUM},
      {GL_TEXTURE_COMPARE_FUNC, GL_NONE, GL_INVALID_ENUM},
      {GL_TEXTURE_RESIDENT, GL_TRUE, GL_INVALID_ENUM},  // queried only
      {GL_TEXTURE_ENV_MODE, GL_MODULATE, GL_INVALID_ENUM},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pname);
    const bool readable = c.pname != GL_TEXTURE_ENV_MODE;
    const Floats before = readable ? TexParameter(GL_TEXTURE_2D, c.pname) : Floats{};
    glTexParameteri(GL_TEXTURE_2D, c.pname, c.value);
    EXPECT_GL_ERROR(c.error);
    glTexParameterf(GL_TEXTURE_2D, c.pname, static_cast<float>(c.value));
    EXPECT_GL_ERROR(c.error);
    glTexParameteriv(GL_TEXTURE_2D, c.pname, &c.value);
    EXPECT_GL_ERROR(c.error);
    if (readable) {
      EXPECT_EQ(TexParameter(GL_TEXTURE_2D, c.pname), before);
    }
    EXPECT_GL_ERROR(GL_NO_ERROR);
  }
  // The scalar forms do not take the border colour.
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1.0f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 4), Floats({0, 0, 0, 0}));
  // Unknown targets, proxies included; unknown names for Get.
  for (GLenum target : {GLenum(GL_PROXY_TEXTURE_2D), GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X),
                        GLenum(GL_TEXTURE_ENV), GLenum(0)}) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    GLint v = 7;
    glGetTexParameteriv(target, GL_TEXTURE_MIN_FILTER, &v);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    EXPECT_EQ(v, 7);
  }
  GLint v = 7;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(v, 7);
  // A float naming no integer rounds to the nearest: 9728.4 is NEAREST (0x2600).
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, 9728.4f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, -1.0f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(TextureState, EnvironmentIsSetAndChecked) {
  for (GLenum mode : {GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE, GL_MODULATE}) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), static_cast<GLint>(mode));
  }
  const float color[4] = {0.25f, 2.0f, -1.0f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  EXPECT_EQ(TexEnv(GL_TEXTURE_ENV_COLOR, 4), Floats({0.25f, 1, 0, 0.5f}));
  for (GLenum f : {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                   GL_DOT3_RGB, GL_DOT3_RGBA}) {
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, f);
    EXPECT_EQ(TexEnvInt(GL_COMBINE_RGB), static_cast<GLint>(f));
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_SUBTRACT);
  EXPECT_EQ(TexEnvInt(GL_COMBINE_ALPHA), GL_SUBTRACT);
  for (GLenum s :
       {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE3}) {
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, s);
    EXPECT_EQ(TexEnvInt(GL_SOURCE2_RGB), static_cast<GLint>(s));
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, s);
    EXPECT_EQ(TexEnvInt(GL_SOURCE1_ALPHA), static_cast<GLint>(s));
  }
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
  EXPECT_EQ(TexEnvInt(GL_OPERAND1_RGB), GL_ONE_MINUS_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  EXPECT_EQ(TexEnvInt(GL_OPERAND2_ALPHA), GL_ONE_MINUS_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
  glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2);
  EXPECT_EQ(TexEnv(GL_RGB_SCALE), Floats({4}));
  EXPECT_EQ(TexEnvInt(GL_ALPHA_SCALE), 2);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -3.5f);
  EXPECT_EQ(TexEnv(GL_TEXTURE_LOD_BIAS, 1, GL_TEXTURE_FILTER_CONTROL), Floats({-3.5f}));
  EXPECT_GL_ERROR(GL_NO_ERROR);

  struct Case {
    GLenum target, pname;
    float value;
    GLenum error;
  };
  const Case cases[] = {
      {GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_SUBTRACT, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGBA, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE4, GL_INVALID_ENUM},  // no fifth unit
      {GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_ONE, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_COLOR, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f, GL_INVALID_VALUE},
      {GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f, GL_INVALID_VALUE},
      {GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1.0f, GL_INVALID_ENUM},
      {GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_NEAREST, GL_INVALID_ENUM},
      {GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_REPLACE, GL_INVALID_ENUM},
      {GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE, GL_INVALID_ENUM},
  };
  const std::vector<GLenum> probes = {
      GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,    GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE0_ALPHA,
      GL_OPERAND0_ALPHA,   GL_OPERAND1_ALPHA, GL_OPERAND0_RGB,  GL_RGB_SCALE,   GL_ALPHA_SCALE};
  auto snapshot = [&] {
    Floats all;
    for (GLenum p : probes) all.push_back(TexEnv(p)[0]);
    for (float c : TexEnv(GL_TEXTURE_ENV_COLOR, 4)) all.push_back(c);
    all.push_back(TexEnv(GL_TEXTURE_LOD_BIAS, 1, GL_TEXTURE_FILTER_CONTROL)[0]);
    return all;
  };
  const Floats before = snapshot();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pname);
    glTexEnvf(c.target, c.pname, c.value);
    EXPECT_GL_ERROR(c.error);
    EXPECT_EQ(snapshot(), before);
  }
  GLint v = 7;
  glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, &v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, &v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(v, 7);
}

// §3.8.13: an integer environment colour converts as a signed colour; read as
// integers it maps linearly back (§6.1.2).
TEST_F(TextureState, EnvironmentColorAsIntegers) {
  const GLint c[4] = {INT_MAX, INT_MAX, INT_MAX, INT_MAX};
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  GLint got[4] = {0, 0, 0, 0};
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, got);
  for (GLint g : got) EXPECT_EQ(g, INT_MAX);
  EXPECT_EQ(TexEnv(GL_TEXTURE_ENV_COLOR, 4), Floats({1, 1, 1, 1}));
}

TEST_F(TextureState, TexGenModesAndPlanes) {
  for (GLenum c : kCoords) {
    for (GLenum mode : {GL_OBJECT_LINEAR, GL_EYE_LINEAR}) {
      glTexGeni(c, GL_TEXTURE_GEN_MODE, mode);
      EXPECT_EQ(TexGenMode(c), static_cast<GLint>(mode));
    }
  }
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(TexGenMode(GL_S), GL_SPHERE_MAP);
  EXPECT_EQ(TexGenMode(GL_T), GL_SPHERE_MAP);
  EXPECT_EQ(TexGenMode(GL_R), GL_REFLECTION_MAP);
  glTexGend(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  EXPECT_EQ(TexGenMode(GL_R), GL_NORMAL_MAP);
  // SPHERE_MAP is for s and t only, the cube map modes not for q.
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(TexGenMode(GL_R), GL_NORMAL_MAP);
  EXPECT_EQ(TexGenMode(GL_Q), GL_EYE_LINEAR);
  EXPECT_EQ(TexGenMode(GL_S), GL_SPHERE_MAP);

  const GLint plane[4] = {1, 2, 3, 4};
  glTexGeniv(GL_Q, GL_OBJECT_PLANE, plane);
  EXPECT_EQ(TexGen(GL_Q, GL_OBJECT_PLANE), Doubles({1, 2, 3, 4}));
  const GLdouble dplane[4] = {0.5, -0.25, 8, 1};
  glTexGendv(GL_R, GL_OBJECT_PLANE, dplane);
  GLint ip[4];
  glGetTexGeniv(GL_R, GL_OBJECT_PLANE, ip);
  EXPECT_EQ(std::vector<GLint>(ip, ip + 4), std::vector<GLint>({1, 0, 8, 1}));  // rounded
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // Unknown coordinates and names (the scalar forms of the planes are Mesa's
  // leniency: tests/api/leniency_test.cpp).
  glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexGeniv(GL_S, GL_TEXTURE_ENV_MODE, plane);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  GLfloat f[4] = {7, 7, 7, 7};
  glGetTexGenfv(GL_S, GL_TEXTURE_ENV_MODE, f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexGenfv(GL_Q + 1, GL_OBJECT_PLANE, f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(f[0], 7);
  EXPECT_EQ(TexGen(GL_S, GL_OBJECT_PLANE), Doubles({1, 0, 0, 0}));
  EXPECT_EQ(TexGen(GL_S, GL_EYE_PLANE), Doubles({1, 0, 0, 0}));
}

// §2.11.4: the eye plane is (p1 p2 p3 p4) M^-1 with the model-view matrix M of
// the moment it is given; later model-view changes leave it alone.
TEST_F(TextureState, EyePlaneTakesTheInverseModelview) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1.0f, 0.0f, 0.0f);
  const GLfloat p[4] = {1, 2, 3, 4};
  glTexGenfv(GL_S, GL_EYE_PLANE, p);
  // M^-1 translates by -1 in x: (1 2 3 4) M^-1 = (1, 2, 3, 4 - 1).
  EXPECT_EQ(TexGen(GL_S, GL_EYE_PLANE), Doubles({1, 2, 3, 3}));
  glLoadIdentity();
  glScalef(2.0f, 4.0f, 1.0f);
  glTexGenfv(GL_T, GL_EYE_PLANE, p);
  // M^-1 = diag(1/2, 1/4, 1, 1): (1/2, 2/4, 3, 4).
  EXPECT_EQ(TexGen(GL_T, GL_EYE_PLANE), Doubles({0.5, 0.5, 3, 4}));
  EXPECT_EQ(TexGen(GL_S, GL_EYE_PLANE), Doubles({1, 2, 3, 3}));
  // The object plane is kept as given.
  glTexGenfv(GL_T, GL_OBJECT_PLANE, p);
  EXPECT_EQ(TexGen(GL_T, GL_OBJECT_PLANE), Doubles({1, 2, 3, 4}));
}

// §2.7: every unit has its own enables, bindings, environment, coordinate
// generation and texture matrix; ACTIVE_TEXTURE picks the one commands see.
TEST_F(TextureState, UnitsAreIndependent) {
  glActiveTexture(GL_TEXTURE2);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_GEN_T);
  glBindTexture(GL_TEXTURE_2D, 5);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(3, 0, 0);
  glPushMatrix();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_TEXTURE_STACK_DEPTH), 2);
  EXPECT_EQ(GetMatrix(GL_TEXTURE_MATRIX)[12], 3.0);

  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_T), GL_FALSE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
  EXPECT_EQ(TexGenMode(GL_T), GL_EYE_LINEAR);
  EXPECT_EQ(GetInt(GL_TEXTURE_STACK_DEPTH), 1);
  EXPECT_EQ(GetMatrix(GL_TEXTURE_MATRIX)[12], 0.0);
  glPopMatrix();  // unit 0's stack has nothing to pop
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);

  glActiveTexture(GL_TEXTURE2);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_TRUE);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_GEN_T, &b);
  EXPECT_EQ(b, GL_TRUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 5);
  EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_DECAL);
  glPopMatrix();
  EXPECT_GL_ERROR(GL_NO_ERROR);

  glActiveTexture(GL_TEXTURE0 + 4);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glActiveTexture(GL_TEXTURE0 - 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE2);
}

TEST_F(TextureState, EnablesOfEveryTarget) {
  for (GLenum cap : {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
                     GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q}) {
    glEnable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_TRUE);
    glDisable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §3.8.12: objects come with the first bind, which fixes their target.
TEST_F(TextureState, BindCreatesObjectsOfOneTarget) {
  GLuint names[3] = {0, 0, 0};
  glGenTextures(3, names);
  EXPECT_NE(names[0], 0u);
  EXPECT_NE(names[0], names[1]);
  EXPECT_NE(names[1], names[2]);
  EXPECT_EQ(glIsTexture(names[0]), GL_FALSE);  // generated, not yet an object
  glBindTexture(GL_TEXTURE_3D, names[0]);
  EXPECT_EQ(glIsTexture(names[0]), GL_TRUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_3D), static_cast<GLint>(names[0]));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  // Another target: INVALID_OPERATION, the binding stays.
  glBindTexture(GL_TEXTURE_2D, names[0]);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);
  // A name never generated binds too.
  glBindTexture(GL_TEXTURE_CUBE_MAP, 1000);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(glIsTexture(1000), GL_TRUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_CUBE_MAP), 1000);
  // A new object has the defaults; rebinding keeps its state.
  glBindTexture(GL_TEXTURE_3D, names[1]);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R), GL_REPEAT);
  glBindTexture(GL_TEXTURE_3D, names[0]);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R), GL_CLAMP_TO_EDGE);
  // 0 binds the default object, whose parameters are its own.
  glBindTexture(GL_TEXTURE_3D, 0);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_3D), 0);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R), GL_REPEAT);
  EXPECT_EQ(glIsTexture(0), GL_FALSE);
  glBindTexture(GL_TEXTURE_ENV, 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(glIsTexture(1 + names[2]), GL_FALSE);
  glGenTextures(-1, names);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  // Generated names avoid the ones in use.
  GLuint more[2] = {0, 0};
  glGenTextures(2, more);
  for (GLuint m : more) {
    EXPECT_NE(m, names[0]);
    EXPECT_NE(m, names[1]);
    EXPECT_NE(m, names[2]);
    EXPECT_NE(m, 1000u);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TextureState, DeleteRevertsBindingsToTheDefault) {
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 7);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, 7);
  glBindTexture(GL_TEXTURE_1D, 8);
  const GLuint doomed[4] = {0, 7, 12345, 7};  // 0 and unused names are ignored
  glDeleteTextures(4, doomed);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(glIsTexture(7), GL_FALSE);
  EXPECT_EQ(glIsTexture(8), GL_TRUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_1D), 8);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);
  // The name is free again: binding it makes a new object with the defaults,
  // which may be of another target.
  glBindTexture(GL_TEXTURE_3D, 7);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  glDeleteTextures(-1, doomed);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  // A generated but unbound name is freed as well.
  GLuint g = 0;
  glGenTextures(1, &g);
  glDeleteTextures(1, &g);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TextureState, PrioritiesAndResidence) {
  glBindTexture(GL_TEXTURE_2D, 3);
  glBindTexture(GL_TEXTURE_1D, 4);
  const GLuint names[4] = {3, 4, 0, 99};
  const GLclampf priorities[4] = {0.25f, 7.0f, 0.5f, 0.5f};
  glPrioritizeTextures(4, names, priorities);  // 0 and 99 are ignored
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY), Floats({0.25f}));
  EXPECT_EQ(TexParameter(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY), Floats({1}));
  EXPECT_EQ(TexParameter(GL_TEXTURE_3D, GL_TEXTURE_PRIORITY), Floats({1}));
  glPrioritizeTextures(-1, names, priorities);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);

  // All resident: TRUE, residences untouched.
  GLboolean residences[2] = {7, 7};
  EXPECT_EQ(glAreTexturesResident(2, names, residences), GL_TRUE);
  EXPECT_EQ(residences[0], 7);
  EXPECT_EQ(residences[1], 7);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // 0 or a name without an object: INVALID_VALUE and FALSE.
  EXPECT_EQ(glAreTexturesResident(3, names, residences), GL_FALSE);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  const GLuint unknown[1] = {99};
  EXPECT_EQ(glAreTexturesResident(1, unknown, residences), GL_FALSE);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(glAreTexturesResident(-1, names, residences), GL_FALSE);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
}

// §2.6.3: every command between Begin and End fails and changes nothing.
TEST_F(TextureState, InsideBeginEndIsInvalidOperation) {
  GLuint name = 0;
  const GLuint one = 1;
  const GLclampf prio = 0.5f;
  GLboolean res = 0;
  GLint iv[4] = {7, 7, 7, 7};
  GLfloat fv[4] = {7, 7, 7, 7};
  GLdouble dv[4] = {7, 7, 7, 7};
  glBindTexture(GL_TEXTURE_2D, 1);
  const std::vector<std::pair<const char*, std::function<void()>>> commands = {
      {"glGenTextures", [&] { glGenTextures(1, &name); }},
      {"glDeleteTextures", [&] { glDeleteTextures(1, &one); }},
      {"glBindTexture", [] { glBindTexture(GL_TEXTURE_2D, 2); }},
      {"glPrioritizeTextures", [&] { glPrioritizeTextures(1, &one, &prio); }},
      {"glAreTexturesResident", [&] { glAreTexturesResident(1, &one, &res); }},
      {"glIsTexture", [] { glIsTexture(1); }},
      {"glActiveTexture", [] { glActiveTexture(GL_TEXTURE1); }},
      {"glTexParameteri", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP); }},
      {"glGetTexParameteriv", [&] { glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, iv); }},
      {"glTexEnvi", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD); }},
      {"glGetTexEnvfv", [&] { glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, fv); }},
      {"glTexGeni", [] { glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); }},
      {"glGetTexGendv", [&] { glGetTexGendv(GL_S, GL_OBJECT_PLANE, dv); }},
      {"glEnable", [] { glEnable(GL_TEXTURE_2D); }},
  };
  for (const auto& [what, command] : commands) {
    SCOPED_TRACE(what);
    glBegin(GL_POINTS);
    command();
    glEnd();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  }
  EXPECT_EQ(name, 0u);
  EXPECT_EQ(res, 0);
  EXPECT_EQ(iv[0], 7);
  EXPECT_EQ(fv[0], 7);
  EXPECT_EQ(dv[0], 7);
  EXPECT_EQ(glIsTexture(1), GL_TRUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 1);
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S), GL_REPEAT);
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY), Floats({1}));
  EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
  EXPECT_EQ(TexGenMode(GL_S), GL_EYE_LINEAR);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_FALSE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.14: TEXTURE_BIT restores every unit's enables, bindings, environment,
// coordinate generation and the bound objects' parameters, and ACTIVE_TEXTURE;
// not the texture matrices.
TEST_F(TextureState, TextureBitRestoresEveryUnit) {
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 10);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glActiveTexture(GL_TEXTURE3);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glPushAttrib(GL_TEXTURE_BIT);

  glActiveTexture(GL_TEXTURE3);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_TEXTURE_GEN_Q);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  const GLfloat plane[4] = {1, 2, 3, 4};
  glTexGenfv(GL_Q, GL_EYE_PLANE, plane);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // unit 3's default 1D
  glActiveTexture(GL_TEXTURE1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);  // object 10
  glBindTexture(GL_TEXTURE_2D, 11);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);  // object 11: not saved
  glMatrixMode(GL_TEXTURE);
  glTranslatef(5, 0, 0);
  glPopAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);

  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE3);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_CUBE_MAP), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_Q), GL_FALSE);
  EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_ADD);
  EXPECT_EQ(TexGenMode(GL_Q), GL_EYE_LINEAR);
  EXPECT_EQ(TexGen(GL_Q, GL_EYE_PLANE), Doubles({0, 0, 0, 0}));
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 10);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S), GL_CLAMP_TO_EDGE);  // into 10
  EXPECT_EQ(GetMatrix(GL_TEXTURE_MATRIX)[12], 5.0);  // matrices are in no group
  glBindTexture(GL_TEXTURE_2D, 11);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S), GL_CLAMP);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// A binding saved by TEXTURE_BIT is restored by name, as glBindTexture binds
// (Mesa does the same): a name deleted meanwhile gets a new object, which
// takes the saved parameters; a name now naming an object of another target
// leaves the default object bound.
TEST_F(TextureState, TextureBitRebindsByName) {
  glBindTexture(GL_TEXTURE_2D, 20);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPushAttrib(GL_TEXTURE_BIT);
  const GLuint name = 20;
  glDeleteTextures(1, &name);
  EXPECT_EQ(glIsTexture(20), GL_FALSE);
  glPopAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 20);
  EXPECT_EQ(glIsTexture(20), GL_TRUE);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER), GL_NEAREST);

  glBindTexture(GL_TEXTURE_2D, 21);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPushAttrib(GL_TEXTURE_BIT);
  const GLuint other = 21;
  glDeleteTextures(1, &other);
  glBindTexture(GL_TEXTURE_1D, 21);  // the name again, a new object of another target
  glPopAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_1D), 0);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER), GL_LINEAR);
  glBindTexture(GL_TEXTURE_1D, 21);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER), GL_LINEAR);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// ENABLE_BIT holds the texture and generation enables of every unit; the rest
// of the texture state is not its.
TEST_F(TextureState, EnableBitRestoresEveryUnitsEnables) {
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE2);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_3D);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_3D);
  glEnable(GL_TEXTURE_1D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);  // not restored: ACTIVE_TEXTURE is TEXTURE_BIT's
  glEnable(GL_TEXTURE_GEN_R);
  glPopAttrib();
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE1);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_R), GL_FALSE);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_2D), GL_TRUE);
  glActiveTexture(GL_TEXTURE2);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_S), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_3D), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_1D), GL_FALSE);
  EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_REPLACE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §5.4: the state commands compile; Gen, Delete, Is and AreTexturesResident
// execute at once.
TEST_F(TextureState, DisplayListsRecordTheStateCommands) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 30);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  const float border[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  const GLuint name = 30;
  const GLclampf prio = 0.75f;
  glPrioritizeTextures(1, &name, &prio);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5f);
  const GLfloat plane[4] = {1, 2, 3, 4};
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_T);
  glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);  // fails when the list runs
  GLuint gen = 0;
  glGenTextures(1, &gen);  // at once
  EXPECT_NE(gen, 0u);
  glBindTexture(GL_TEXTURE_1D, 31);  // compiled: no object yet
  EXPECT_EQ(glIsTexture(31), GL_FALSE);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
  EXPECT_EQ(glIsTexture(30), GL_FALSE);

  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 0, 0);  // the eye plane takes the model-view of execution
  glCallList(list);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE1);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 30);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_1D), 31);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T), GL_CLAMP);
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 4),
            Floats({0.5f, 0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(TexParameter(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY), Floats({0.75f}));
  EXPECT_EQ(TexEnvInt(GL_TEXTURE_ENV_MODE), GL_COMBINE);
  EXPECT_EQ(TexEnv(GL_TEXTURE_LOD_BIAS, 1, GL_TEXTURE_FILTER_CONTROL), Floats({1.5f}));
  EXPECT_EQ(TexEnv(GL_RGB_SCALE), Floats({1}));
  EXPECT_EQ(TexGen(GL_S, GL_EYE_PLANE), Doubles({1, 2, 3, 3}));
  EXPECT_EQ(TexGenMode(GL_T), GL_SPHERE_MAP);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_T), GL_TRUE);

  // A deleted object the list binds is made again, with the defaults.
  glDeleteTextures(1, &name);
  glActiveTexture(GL_TEXTURE0);
  glCallList(list);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 30);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T), GL_CLAMP);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER), GL_NEAREST_MIPMAP_LINEAR);
  // A bind of the wrong target fails when the list runs.
  const GLuint list2 = glGenLists(1);
  glNewList(list2, GL_COMPILE_AND_EXECUTE);
  glBindTexture(GL_TEXTURE_3D, 30);
  glEndList();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glCallList(list2);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glDeleteLists(list, 1);
  glDeleteLists(list2, 1);
}

// §3.8.12: contexts sharing lists share texture objects; each keeps its own
// bindings and default objects, and a shared object deleted in one context
// lives on where it is still bound.
TEST_F(TextureState, SharedContextsShareObjects) {
  glBindTexture(GL_TEXTURE_2D, 40);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP);  // this context's default 3D

  OSMesaContext shared = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, ctx_);
  ASSERT_NE(shared, nullptr);
  std::vector<uint8_t> pixels(16 * 16 * 4);
  ASSERT_EQ(OSMesaMakeCurrent(shared, pixels.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  EXPECT_EQ(glIsTexture(40), GL_TRUE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S), GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 40);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  glBindTexture(GL_TEXTURE_1D, 41);
  glBindTexture(GL_TEXTURE_2D, 40);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
  EXPECT_GL_ERROR(GL_NO_ERROR);

  ASSERT_EQ(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight), GL_TRUE);
  EXPECT_EQ(glIsTexture(41), GL_TRUE);
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T), GL_MIRRORED_REPEAT);
  const GLuint name = 40;
  glDeleteTextures(1, &name);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 0);

  ASSERT_EQ(OSMesaMakeCurrent(shared, pixels.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  EXPECT_EQ(glIsTexture(40), GL_FALSE);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), 40);  // still bound here
  EXPECT_EQ(TexParameterInt(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER), GL_NEAREST);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  ASSERT_EQ(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight), GL_TRUE);
  OSMesaDestroyContext(shared);

  // Unshared contexts have their own names.
  OSMesaContext alone = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(alone, pixels.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  EXPECT_EQ(glIsTexture(41), GL_FALSE);
  ASSERT_EQ(OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight), GL_TRUE);
  OSMesaDestroyContext(alone);
}

// The extensions' commands are the core ones (tools/glgen.py).
TEST_F(TextureState, ExtensionAliasesAreTheCoreCommands) {
  const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  for (const char* name :
       {"GL_ARB_multitexture", "GL_EXT_texture_object", "GL_ARB_texture_env_combine",
        "GL_ARB_texture_env_crossbar", "GL_ARB_texture_cube_map", "GL_EXT_texture_lod_bias"})
    EXPECT_NE(ext.find(std::string(name) + " "), std::string::npos) << name;
  using Gen = void(APIENTRY*)(GLsizei, GLuint*);
  using Bind = void(APIENTRY*)(GLenum, GLuint);
  using Is = GLboolean(APIENTRY*)(GLuint);
  using Active = void(APIENTRY*)(GLenum);
  auto gen = reinterpret_cast<Gen>(OSMesaGetProcAddress("glGenTexturesEXT"));
  auto bind = reinterpret_cast<Bind>(OSMesaGetProcAddress("glBindTextureEXT"));
  auto is = reinterpret_cast<Is>(OSMesaGetProcAddress("glIsTextureEXT"));
  auto active = reinterpret_cast<Active>(OSMesaGetProcAddress("glActiveTextureARB"));
  ASSERT_TRUE(gen && bind && is && active);
  for (const char* f :
       {"glDeleteTexturesEXT", "glAreTexturesResidentEXT", "glPrioritizeTexturesEXT",
        "glTexImage3DEXT", "glTexSubImage3DEXT", "glCopyTexSubImage3DEXT",
        "glClientActiveTextureARB", "glMultiTexCoord2fARB", "glMultiTexCoord4svARB"})
    EXPECT_NE(OSMesaGetProcAddress(f), nullptr) << f;
  GLuint name = 0;
  gen(1, &name);
  active(GL_TEXTURE1);
  bind(GL_TEXTURE_2D, name);
  EXPECT_EQ(is(name), GL_TRUE);
  EXPECT_EQ(GetInt(GL_ACTIVE_TEXTURE), GL_TEXTURE1);
  EXPECT_EQ(GetInt(GL_TEXTURE_BINDING_2D), static_cast<GLint>(name));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test

namespace utahgl_test {
namespace {

// Table 6.25: the texturing hints (1.3, 1.4) start DONT_CARE and take the three modes.
TEST_F(TextureState, TexturingHints) {
  for (GLenum target : {GL_GENERATE_MIPMAP_HINT, GL_TEXTURE_COMPRESSION_HINT}) {
    EXPECT_EQ(GetInt(target), GL_DONT_CARE);
    glHint(target, GL_NICEST);
    EXPECT_EQ(GetInt(target), GL_NICEST);
    glHint(target, GL_LINEAR);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    EXPECT_EQ(GetInt(target), GL_NICEST);
  }
  glPushAttrib(GL_HINT_BIT);
  glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
  glPopAttrib();
  EXPECT_EQ(GetInt(GL_GENERATE_MIPMAP_HINT), GL_NICEST);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test
