// §3.2.1: multisampling state through the public API: defaults, the enables,
// glSampleCoverage's clamp, display lists, attribute groups, errors, and the
// framebuffer's SAMPLE_BUFFERS and SAMPLES (an OSMesa buffer has one sample).
#include <GL/osmesa.h>

#include <cmath>
#include <limits>
#include <utility>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiMultisample = GLTest;

const GLenum kEnables[] = {GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
                           GL_SAMPLE_COVERAGE};

float CoverageValue() { return GetFloats(GL_SAMPLE_COVERAGE_VALUE, 1)[0]; }

GLboolean CoverageInvert() {
  GLboolean b = 7;
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &b);
  return b;
}

TEST_F(ApiMultisample, Defaults) {
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_COVERAGE), GL_FALSE);
  EXPECT_EQ(CoverageValue(), 1.0f);
  EXPECT_EQ(CoverageInvert(), GL_FALSE);
  EXPECT_EQ(GetInt(GL_SAMPLE_BUFFERS), 0);
  EXPECT_EQ(GetInt(GL_SAMPLES), 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMultisample, EnablesToggleAndQueryAsBooleans) {
  for (GLenum cap : kEnables) {
    glEnable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_TRUE) << cap;
    EXPECT_EQ(GetInt(cap), 1) << cap;
    glDisable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE) << cap;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMultisample, CoverageValueIsClampedAndInvertKept) {
  glSampleCoverage(0.25f, GL_TRUE);
  EXPECT_EQ(CoverageValue(), 0.25f);
  EXPECT_EQ(CoverageInvert(), GL_TRUE);
  glSampleCoverage(3.0f, GL_FALSE);
  EXPECT_EQ(CoverageValue(), 1.0f);
  EXPECT_EQ(CoverageInvert(), GL_FALSE);
  glSampleCoverage(-2.0f, 5);  // any non-zero boolean is TRUE
  EXPECT_EQ(CoverageValue(), 0.0f);
  EXPECT_EQ(CoverageInvert(), GL_TRUE);
  glSampleCoverage(std::numeric_limits<float>::quiet_NaN(), GL_FALSE);
  EXPECT_EQ(CoverageValue(), 0.0f);
  glSampleCoverage(std::numeric_limits<float>::infinity(), GL_FALSE);
  EXPECT_EQ(CoverageValue(), 1.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// The ARB_multisample names are the core ones.
TEST_F(ApiMultisample, ArbAliasIsTheCoreCommand) {
  EXPECT_NE(std::string(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)))
                .find("GL_ARB_multisample"),
            std::string::npos);
  auto* arb =
      reinterpret_cast<PFNGLSAMPLECOVERAGEARBPROC>(OSMesaGetProcAddress("glSampleCoverageARB"));
  ASSERT_NE(arb, nullptr);
  arb(0.5f, GL_TRUE);
  EXPECT_EQ(CoverageValue(), 0.5f);
  EXPECT_EQ(CoverageInvert(), GL_TRUE);
  EXPECT_NE(OSMesaGetProcAddress("glSampleCoverage"), nullptr);
  EXPECT_EQ(GL_MULTISAMPLE_ARB, GL_MULTISAMPLE);
  EXPECT_EQ(GL_MULTISAMPLE_BIT_ARB, GL_MULTISAMPLE_BIT);
}

// §2.6.3: not between Begin and End; the state stays.
TEST_F(ApiMultisample, InsideBeginEndIsAnError) {
  glSampleCoverage(0.5f, GL_TRUE);
  glBegin(GL_POINTS);
  glSampleCoverage(0.75f, GL_FALSE);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(CoverageValue(), 0.5f);
  EXPECT_EQ(CoverageInvert(), GL_TRUE);
  glBegin(GL_POINTS);
  glGetIntegerv(GL_SAMPLES, nullptr);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// §5.4: glSampleCoverage is compiled (clamped when it executes) and runs with the list.
TEST_F(ApiMultisample, CompiledIntoDisplayLists) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSampleCoverage(2.0f, GL_TRUE);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_SAMPLE_COVERAGE);
  glEndList();
  EXPECT_EQ(CoverageValue(), 1.0f);
  EXPECT_EQ(CoverageInvert(), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  glCallList(list);
  EXPECT_EQ(CoverageValue(), 1.0f);
  EXPECT_EQ(CoverageInvert(), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_COVERAGE), GL_TRUE);
  glSampleCoverage(0.5f, GL_FALSE);
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glSampleCoverage(0.125f, GL_TRUE);
  glEndList();
  EXPECT_EQ(CoverageValue(), 0.125f);
  glSampleCoverage(0.5f, GL_FALSE);
  glCallList(list);
  EXPECT_EQ(CoverageValue(), 0.125f);
  EXPECT_EQ(CoverageInvert(), GL_TRUE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.14: MULTISAMPLE_BIT holds the enables and the coverage value and invert;
// ENABLE_BIT holds the enables only.
TEST_F(ApiMultisample, PushAttribGroups) {
  const std::pair<GLbitfield, bool> cases[] = {
      {GL_MULTISAMPLE_BIT, true}, {GL_ENABLE_BIT, false}, {GL_ALL_ATTRIB_BITS, true}};
  for (const auto& [mask, value_too] : cases) {
    glSampleCoverage(0.25f, GL_FALSE);
    glPushAttrib(mask);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.75f, GL_TRUE);
    glPopAttrib();
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE) << mask;
    EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE), GL_FALSE) << mask;
    EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), GL_FALSE) << mask;
    EXPECT_EQ(glIsEnabled(GL_SAMPLE_COVERAGE), GL_FALSE) << mask;
    EXPECT_EQ(CoverageValue(), value_too ? 0.25f : 0.75f) << mask;
    EXPECT_EQ(CoverageInvert(), value_too ? GL_FALSE : GL_TRUE) << mask;
    glEnable(GL_MULTISAMPLE);
  }
  // Another group leaves them alone.
  glPushAttrib(GL_POLYGON_BIT);
  glSampleCoverage(0.5f, GL_FALSE);
  glDisable(GL_MULTISAMPLE);
  glPopAttrib();
  EXPECT_EQ(CoverageValue(), 0.5f);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_FALSE);
}

}  // namespace
}  // namespace utahgl_test
