// Mesa's harmless leniencies (src/state/leniencies.inc), each in both modes:
// by default the call does what Mesa 22.3 does (values from its OSMesa);
// with UTAHGL_STRICT=1 it records the spec's error and changes nothing. One
// test per row of the table, so a new row without a check does not compile,
// and the README's table must list the rows as they are.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "api/gl_test.h"

#ifdef UTAHGL_TEST_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace utahgl_test {
namespace {

class Leniency : public GLTest, public ::testing::WithParamInterface<bool> {
 protected:
  void SetUp() override {
    // Each context reads the switch when it is created.
    if (Strict())
      setenv("UTAHGL_STRICT", "1", 1);
    else
      unsetenv("UTAHGL_STRICT");
    GLTest::SetUp();
  }
  void TearDown() override {
    GLTest::TearDown();
    unsetenv("UTAHGL_STRICT");
  }
  bool Strict() const { return GetParam(); }

  // The error a relaxed call records: none, or the spec's.
  GLenum Relaxed() const { return Strict() ? GL_INVALID_ENUM : GL_NO_ERROR; }

  // After a relaxed call: `got` is `lenient` by default and `unchanged` when strict.
  void ExpectValues(const std::vector<float>& got, const std::vector<float>& lenient,
                    const std::vector<float>& unchanged, const char* what) {
    const std::vector<float>& want = Strict() ? unchanged : lenient;
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t i = 0; i < want.size(); ++i)
      EXPECT_NEAR(got[i], want[i], 1e-6) << what << "[" << i << "]";
  }

  void CheckkEnableClientArray();
  void CheckkScalarLight();
  void CheckkScalarLightModel();
  void CheckkScalarTexGen();
  void CheckkScalarTexEnv();
  void CheckkScalarFog();
  void CheckkScalarPointParameter();
  void CheckkEglRenderableType();
};

#define UTAHGL_LENIENCY(id, section, rule, lenient, strict) \
  TEST_P(Leniency, id) { Check##id(); }
#include "state/leniencies.inc"
#undef UTAHGL_LENIENCY

INSTANTIATE_TEST_SUITE_P(Modes, Leniency, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Strict" : "Lenient"; });

// Mesa: glEnable / glDisable of each array work as glEnableClientState /
// glDisableClientState; TEXTURE_COORD_ARRAY is the client active unit's.
void Leniency::CheckkEnableClientArray() {
  const GLenum arrays[] = {GL_VERTEX_ARRAY,         GL_NORMAL_ARRAY,         GL_COLOR_ARRAY,
                           GL_INDEX_ARRAY,          GL_TEXTURE_COORD_ARRAY,  GL_EDGE_FLAG_ARRAY,
                           GL_FOG_COORDINATE_ARRAY, GL_SECONDARY_COLOR_ARRAY};
  for (GLenum a : arrays) {
    glEnable(a);
    EXPECT_GL_ERROR(Relaxed()) << "glEnable 0x" << std::hex << a;
    EXPECT_EQ(glIsEnabled(a), Strict() ? GL_FALSE : GL_TRUE) << std::hex << a;
    glEnableClientState(a);
    glDisable(a);
    EXPECT_GL_ERROR(Relaxed()) << "glDisable 0x" << std::hex << a;
    EXPECT_EQ(glIsEnabled(a), Strict() ? GL_TRUE : GL_FALSE) << std::hex << a;
    glDisableClientState(a);
  }
  glClientActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_COORD_ARRAY);
  EXPECT_GL_ERROR(Relaxed());
  glClientActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_FALSE);
  glClientActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), Strict() ? GL_FALSE : GL_TRUE);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  // Compiled into a list, as Mesa compiles it: nothing happens until it runs.
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(GL_VERTEX_ARRAY);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
  glCallList(list);
  EXPECT_GL_ERROR(Relaxed());
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), Strict() ? GL_FALSE : GL_TRUE);
}

std::vector<float> Light(GLenum pname, int n) {
  std::vector<float> v(n, -12345.0f);
  glGetLightfv(GL_LIGHT1, pname, v.data());
  return v;
}

// Mesa: glLight{if}(p, v) is glLight{if}v(p, {v, 0, 0, 0}); glLighti's colour
// maps as glLightiv's does (2^30 is one half). GL_LIGHT1's defaults stay when strict.
void Leniency::CheckkScalarLight() {
  struct Case {
    GLenum pname;
    std::vector<float> defaults;
  };
  const Case cases[] = {{GL_AMBIENT, {0, 0, 0, 1}},
                        {GL_DIFFUSE, {0, 0, 0, 1}},
                        {GL_SPECULAR, {0, 0, 0, 1}},
                        {GL_POSITION, {0, 0, 1, 0}},
                        {GL_SPOT_DIRECTION, {0, 0, -1}}};
  for (const Case& c : cases) {
    const int n = static_cast<int>(c.defaults.size());
    glLightf(GL_LIGHT1, c.pname, 0.5f);
    EXPECT_GL_ERROR(Relaxed());
    std::vector<float> half(n, 0.0f);
    half[0] = 0.5f;
    ExpectValues(Light(c.pname, n), half, c.defaults, "glLightf");
    glLightfv(GL_LIGHT1, c.pname, c.defaults.data());
    glLighti(GL_LIGHT1, c.pname, 1 << 30);
    EXPECT_GL_ERROR(Relaxed());
    const bool color = c.pname != GL_POSITION && c.pname != GL_SPOT_DIRECTION;
    std::vector<float> want(n, 0.0f);
    want[0] = color ? 0.5f : static_cast<float>(1 << 30);
    ExpectValues(Light(c.pname, n), want, c.defaults, "glLighti");
    glLightfv(GL_LIGHT1, c.pname, c.defaults.data());
  }
}

void Leniency::CheckkScalarLightModel() {
  const std::vector<float> defaults = {0.2f, 0.2f, 0.2f, 1.0f};
  glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(GetFloats(GL_LIGHT_MODEL_AMBIENT, 4), {0.5f, 0, 0, 0}, defaults, "glLightModelf");
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, defaults.data());
  glLightModeli(GL_LIGHT_MODEL_AMBIENT, 1 << 30);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(GetFloats(GL_LIGHT_MODEL_AMBIENT, 4), {0.5f, 0, 0, 0}, defaults, "glLightModeli");
}

std::vector<float> TexGenPlane(GLenum coord, GLenum pname) {
  std::vector<float> v(4, -12345.0f);
  glGetTexGenfv(coord, pname, v.data());
  return v;
}

// Mesa: the plane (v, 0, 0, 0); the eye plane through the inverse model-view,
// here the identity.
void Leniency::CheckkScalarTexGen() {
  const std::vector<float> s = {1, 0, 0, 0}, t = {0, 1, 0, 0}, zero = {0, 0, 0, 0};
  glTexGenf(GL_S, GL_OBJECT_PLANE, 0.5f);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(TexGenPlane(GL_S, GL_OBJECT_PLANE), {0.5f, 0, 0, 0}, s, "glTexGenf");
  glTexGeni(GL_T, GL_EYE_PLANE, 2);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(TexGenPlane(GL_T, GL_EYE_PLANE), {2, 0, 0, 0}, t, "glTexGeni");
  glTexGend(GL_R, GL_OBJECT_PLANE, 0.25);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(TexGenPlane(GL_R, GL_OBJECT_PLANE), {0.25f, 0, 0, 0}, zero, "glTexGend");
}

// Mesa: the colour (v, 0, 0, 0) with glTexEnvi's integer converted as a
// float, not mapped: 2^30 clamps to 1.
void Leniency::CheckkScalarTexEnv() {
  const std::vector<float> defaults = {0, 0, 0, 0};
  auto color = [] {
    std::vector<float> v(4, -12345.0f);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v.data());
    return v;
  };
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(color(), {0.5f, 0, 0, 0}, defaults, "glTexEnvf");
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, defaults.data());
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1 << 30);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(color(), {1, 0, 0, 0}, defaults, "glTexEnvi");
}

// Mesa: as for the texture environment colour.
void Leniency::CheckkScalarFog() {
  const std::vector<float> defaults = {0, 0, 0, 0};
  glFogf(GL_FOG_COLOR, 0.5f);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(GetFloats(GL_FOG_COLOR, 4), {0.5f, 0, 0, 0}, defaults, "glFogf");
  glFogfv(GL_FOG_COLOR, defaults.data());
  glFogi(GL_FOG_COLOR, 1 << 30);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(GetFloats(GL_FOG_COLOR, 4), {1, 0, 0, 0}, defaults, "glFogi");
}

void Leniency::CheckkScalarPointParameter() {
  const std::vector<float> defaults = {1, 0, 0};
  glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 0.5f);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(GetFloats(GL_POINT_DISTANCE_ATTENUATION, 3), {0.5f, 0, 0}, defaults,
               "glPointParameterf");
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, defaults.data());
  glPointParameteri(GL_POINT_DISTANCE_ATTENUATION, 2);
  EXPECT_GL_ERROR(Relaxed());
  ExpectValues(GetFloats(GL_POINT_DISTANCE_ATTENUATION, 3), {2, 0, 0}, defaults,
               "glPointParameteri");
}

// The README's table (section Environment, UTAHGL_STRICT) has one row per
// leniency, as the table in code words it.
TEST(LeniencyTable, ReadmeListsEveryRow) {
  std::ifstream in(UTAHGL_README_PATH);
  ASSERT_TRUE(in) << UTAHGL_README_PATH;
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  int rows = 0;
#define UTAHGL_LENIENCY(id, section, rule, lenient, strict)                                    \
  ++rows;                                                                                      \
  EXPECT_NE(readme.find(std::string("| ") + rule + " | " + section + " | " + lenient + " | " + \
                        strict + " |\n"),                                                      \
            std::string::npos)                                                                 \
      << "README.md lacks the row of " #id;
#include "state/leniencies.inc"
#undef UTAHGL_LENIENCY
  // No row more than the table has: the rows sit between the table's header and a blank line.
  const size_t head = readme.find("| rule relaxed | § | by default | `UTAHGL_STRICT=1` |\n");
  ASSERT_NE(head, std::string::npos);
  const size_t start = readme.find('\n', readme.find('\n', head) + 1) + 1;
  const size_t end = readme.find("\n\n", start);
  int listed = 0;
  for (size_t i = start; i < end; i = readme.find('\n', i) + 1) ++listed;
  EXPECT_EQ(listed, rows);
}

// EGL 1.5 §3.4.1 on the surfaceless platform: a request with EGL_OPENGL_ES_BIT
// (and the default, the same bit) finds utahgl's OpenGL configurations only by default.
void Leniency::CheckkEglRenderableType() {
#ifdef UTAHGL_TEST_EGL
  const EGLDisplay dpy =
      eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  ASSERT_TRUE(eglInitialize(dpy, nullptr, nullptr));
  for (const std::vector<EGLint>& request :
       {std::vector<EGLint>{EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_SURFACE_TYPE,
                            EGL_PBUFFER_BIT, EGL_NONE},
        std::vector<EGLint>{EGL_CONFORMANT, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                            EGL_NONE},
        std::vector<EGLint>{EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE}}) {
    EGLint n = -1;
    ASSERT_TRUE(eglChooseConfig(dpy, request.data(), nullptr, 0, &n));
    if (Strict())
      EXPECT_EQ(n, 0) << request[0];
    else
      EXPECT_GT(n, 0) << request[0];
  }
  const EGLint gl[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                       EGL_NONE};
  EGLint n = 0;
  ASSERT_TRUE(eglChooseConfig(dpy, gl, nullptr, 0, &n));
  EXPECT_GT(n, 0);  // OpenGL requests match in both modes
  eglTerminate(dpy);
#else
  GTEST_SKIP() << "built without the EGL face";
#endif
}

}  // namespace
}  // namespace utahgl_test
