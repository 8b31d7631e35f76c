// The error rules of §2.5 and of each command: the error recorded, and that the
// failed command changed nothing (state queried before and after).
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiErrors = GLTest;

constexpr GLenum kBogus = 0x7ABC;  // no GL enum has this value

struct Case {
  const char* what;
  std::function<void()> call;
  GLenum error;
};

// Runs each case on the same context: the error it records, then the state it
// must not have changed.
void ExpectErrorsAndNoChange(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    ASSERT_GL_ERROR(GL_NO_ERROR);
    const Snapshot before = TakeSnapshot();
    ASSERT_GL_ERROR(GL_NO_ERROR);
    c.call();
    EXPECT_GL_ERROR(c.error);
    EXPECT_TRUE(SameState(before, TakeSnapshot()));
    ASSERT_GL_ERROR(GL_NO_ERROR);
  }
}

// Puts some non-default state in place first, so "unchanged" means something.
void SetNonDefaultState() {
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 2, 3);
  glMatrixMode(GL_MODELVIEW);
  glScalef(2, 3, 4);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glViewport(1, 2, 20, 10);
  const float spec[4] = {0.5f, 0.25f, 0.125f, 1.0f};
  glLightfv(GL_LIGHT2, GL_SPECULAR, spec);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 7.0f);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_FLAT);
  glCullFace(GL_FRONT);
  glDepthFunc(GL_GEQUAL);
  glHint(GL_FOG_HINT, GL_NICEST);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
}

// §2.5 and each command's errors: an unknown enum is INVALID_ENUM.
TEST_F(ApiErrors, UnknownEnumsAreInvalidEnum) {
  SetNonDefaultState();
  ASSERT_GL_ERROR(GL_NO_ERROR);
  const float v4[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  float out[16] = {};
  GLint iout[16] = {};
  GLboolean bout[16] = {};
  double dout[16] = {};
  uint8_t pixels[64] = {};
  ExpectErrorsAndNoChange({
      {"glBegin(POLYGON + 1)", [] { glBegin(GL_POLYGON + 1); }, GL_INVALID_ENUM},
      {"glBegin(bogus)", [] { glBegin(kBogus); }, GL_INVALID_ENUM},
      {"glMatrixMode(LIGHTING)", [] { glMatrixMode(GL_LIGHTING); }, GL_INVALID_ENUM},
      {"glEnable(bogus)", [] { glEnable(kBogus); }, GL_INVALID_ENUM},
      {"glEnable(TRIANGLES)", [] { glEnable(GL_TRIANGLES); }, GL_INVALID_ENUM},
      {"glDisable(bogus)", [] { glDisable(kBogus); }, GL_INVALID_ENUM},
      {"glIsEnabled(bogus)", [] { EXPECT_EQ(glIsEnabled(kBogus), GL_FALSE); }, GL_INVALID_ENUM},
      {"glLightfv(LIGHT0 + 8)", [&] { glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v4); }, GL_INVALID_ENUM},
      {"glLightfv(bogus light)", [&] { glLightfv(kBogus, GL_DIFFUSE, v4); }, GL_INVALID_ENUM},
      {"glLightfv(SHININESS)", [&] { glLightfv(GL_LIGHT0, GL_SHININESS, v4); }, GL_INVALID_ENUM},
      {"glGetLightfv(bogus)", [&] { glGetLightfv(GL_LIGHT0, kBogus, out); }, GL_INVALID_ENUM},
      {"glGetLightfv(LIGHT0 + 8)", [&] { glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, out); },
       GL_INVALID_ENUM},
      {"glLightModelfv(bogus)", [&] { glLightModelfv(kBogus, v4); }, GL_INVALID_ENUM},
      {"glLightModeli(COLOR_CONTROL, FRONT)",
       [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT); }, GL_INVALID_ENUM},
      {"glMaterialfv(LEFT)", [&] { glMaterialfv(GL_LEFT, GL_AMBIENT, v4); }, GL_INVALID_ENUM},
      {"glMaterialfv(POSITION)", [&] { glMaterialfv(GL_FRONT, GL_POSITION, v4); }, GL_INVALID_ENUM},
      {"glMaterialf(AMBIENT)", [] { glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f); }, GL_INVALID_ENUM},
      {"glGetMaterialfv(FRONT_AND_BACK)",
       [&] { glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, out); }, GL_INVALID_ENUM},
      {"glGetMaterialfv(bogus)", [&] { glGetMaterialfv(GL_FRONT, kBogus, out); }, GL_INVALID_ENUM},
      {"glColorMaterial(LEFT)", [] { glColorMaterial(GL_LEFT, GL_AMBIENT); }, GL_INVALID_ENUM},
      {"glColorMaterial(SHININESS)", [] { glColorMaterial(GL_FRONT, GL_SHININESS); },
       GL_INVALID_ENUM},
      {"glShadeModel(LINE)", [] { glShadeModel(GL_LINE); }, GL_INVALID_ENUM},
      {"glCullFace(LEFT)", [] { glCullFace(GL_LEFT); }, GL_INVALID_ENUM},
      {"glFrontFace(FRONT)", [] { glFrontFace(GL_FRONT); }, GL_INVALID_ENUM},
      {"glDepthFunc(NEVER - 1)", [] { glDepthFunc(GL_NEVER - 1); }, GL_INVALID_ENUM},
      {"glDepthFunc(ALWAYS + 1)", [] { glDepthFunc(GL_ALWAYS + 1); }, GL_INVALID_ENUM},
      {"glHint(bogus target)", [] { glHint(kBogus, GL_NICEST); }, GL_INVALID_ENUM},
      {"glHint(bogus mode)", [] { glHint(GL_FOG_HINT, GL_FRONT); }, GL_INVALID_ENUM},
      {"glGetFloatv(bogus)", [&] { glGetFloatv(kBogus, out); }, GL_INVALID_ENUM},
      {"glGetIntegerv(bogus)", [&] { glGetIntegerv(kBogus, iout); }, GL_INVALID_ENUM},
      {"glGetBooleanv(bogus)", [&] { glGetBooleanv(kBogus, bout); }, GL_INVALID_ENUM},
      {"glGetDoublev(bogus)", [&] { glGetDoublev(kBogus, dout); }, GL_INVALID_ENUM},
      {"glGetString(bogus)", [] { EXPECT_EQ(glGetString(kBogus), nullptr); }, GL_INVALID_ENUM},
      {"glPixelStorei(bogus)", [] { glPixelStorei(kBogus, 1); }, GL_INVALID_ENUM},
      {"glPixelStoref(bogus)", [] { glPixelStoref(kBogus, 1.0f); }, GL_INVALID_ENUM},
      {"glReadPixels(format TRIANGLES)",
       [&] { glReadPixels(0, 0, 1, 1, GL_TRIANGLES, GL_UNSIGNED_BYTE, pixels); }, GL_INVALID_ENUM},
      {"glReadPixels(type RGBA)", [&] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_RGBA, pixels); },
       GL_INVALID_ENUM},
  });
  // A failed glGet writes nothing.
  for (float f : out) EXPECT_EQ(f, 0.0f);
  for (GLint i : iout) EXPECT_EQ(i, 0);
  for (GLboolean b : bout) EXPECT_EQ(b, GL_FALSE);
  for (double d : dout) EXPECT_EQ(d, 0.0);
  for (uint8_t p : pixels) EXPECT_EQ(p, 0);
}

// §2.11.2, §2.11.1, §2.14.2, §4.2.3, §4.3: values out of range are INVALID_VALUE.
TEST_F(ApiErrors, OutOfRangeValuesAreInvalidValue) {
  SetNonDefaultState();
  ASSERT_GL_ERROR(GL_NO_ERROR);
  uint8_t pixels[64] = {};
  const float neg[1] = {-0.5f};
  ExpectErrorsAndNoChange({
      {"glFrustum n = 0", [] { glFrustum(-1, 1, -1, 1, 0, 10); }, GL_INVALID_VALUE},
      {"glFrustum n < 0", [] { glFrustum(-1, 1, -1, 1, -1, 10); }, GL_INVALID_VALUE},
      {"glFrustum f < 0", [] { glFrustum(-1, 1, -1, 1, 1, -10); }, GL_INVALID_VALUE},
      {"glFrustum l == r", [] { glFrustum(1, 1, -1, 1, 1, 10); }, GL_INVALID_VALUE},
      {"glFrustum b == t", [] { glFrustum(-1, 1, 2, 2, 1, 10); }, GL_INVALID_VALUE},
      {"glFrustum n == f", [] { glFrustum(-1, 1, -1, 1, 3, 3); }, GL_INVALID_VALUE},
      {"glOrtho l == r", [] { glOrtho(2, 2, -1, 1, -1, 1); }, GL_INVALID_VALUE},
      {"glOrtho b == t", [] { glOrtho(-1, 1, 0, 0, -1, 1); }, GL_INVALID_VALUE},
      {"glOrtho n == f", [] { glOrtho(-1, 1, -1, 1, 5, 5); }, GL_INVALID_VALUE},
      {"glViewport width < 0", [] { glViewport(0, 0, -1, 10); }, GL_INVALID_VALUE},
      {"glViewport height < 0", [] { glViewport(0, 0, 10, -1); }, GL_INVALID_VALUE},
      {"spot exponent 128.5", [] { glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 128.5f); },
       GL_INVALID_VALUE},
      {"spot exponent -1", [] { glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, -1.0f); }, GL_INVALID_VALUE},
      {"spot cutoff 95", [] { glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 95.0f); }, GL_INVALID_VALUE},
      {"spot cutoff -1", [] { glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, -1.0f); }, GL_INVALID_VALUE},
      {"spot cutoff 179 (iv)", [] { glLighti(GL_LIGHT2, GL_SPOT_CUTOFF, 179); }, GL_INVALID_VALUE},
      {"constant attenuation < 0", [] { glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, -0.5f); },
       GL_INVALID_VALUE},
      {"linear attenuation < 0", [&] { glLightfv(GL_LIGHT2, GL_LINEAR_ATTENUATION, neg); },
       GL_INVALID_VALUE},
      {"quadratic attenuation < 0", [] { glLighti(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, -1); },
       GL_INVALID_VALUE},
      {"shininess 129", [] { glMaterialf(GL_FRONT, GL_SHININESS, 129.0f); }, GL_INVALID_VALUE},
      {"shininess -1", [] { glMateriali(GL_BACK, GL_SHININESS, -1); }, GL_INVALID_VALUE},
      {"glClear(unknown bit)", [] { glClear(GL_COLOR_BUFFER_BIT | 0x00000001u); },
       GL_INVALID_VALUE},
      {"glClear(0x80000000)", [] { glClear(0x80000000u); }, GL_INVALID_VALUE},
      {"glReadPixels width < 0",
       [&] { glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels); }, GL_INVALID_VALUE},
      {"glReadPixels height < 0",
       [&] { glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, pixels); }, GL_INVALID_VALUE},
      {"glBitmap width < 0", [&] { glBitmap(-1, 1, 0, 0, 3, 3, pixels); }, GL_INVALID_VALUE},
      {"glBitmap height < 0", [&] { glBitmap(1, -8, 0, 0, 3, 3, pixels); }, GL_INVALID_VALUE},
      {"glPixelStorei(PACK_ALIGNMENT, 3)", [] { glPixelStorei(GL_PACK_ALIGNMENT, 3); },
       GL_INVALID_VALUE},
      {"glPixelStorei(UNPACK_ALIGNMENT, 0)", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 0); },
       GL_INVALID_VALUE},
      {"glPixelStorei(PACK_ROW_LENGTH, -1)", [] { glPixelStorei(GL_PACK_ROW_LENGTH, -1); },
       GL_INVALID_VALUE},
      {"glPixelStoref(UNPACK_ALIGNMENT, 16)", [] { glPixelStoref(GL_UNPACK_ALIGNMENT, 16.0f); },
       GL_INVALID_VALUE},
  });
  for (uint8_t p : pixels) EXPECT_EQ(p, 0);
}

// §4.2.3: a glClear with an unknown bit (0x2 is POINT_BIT, an attribute bit)
// clears nothing at all.
TEST_F(ApiErrors, RejectedClearLeavesTheBufferAlone) {
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();  // the buffer is the caller's to read once rendering is finished
  ASSERT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(Pixel(3, 4), (std::array<uint8_t, 4>{255, 255, 255, 255}));
  const std::vector<uint8_t> white = buffer_;
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | 0x00000002u);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glFinish();
  EXPECT_EQ(buffer_, white);
}

// The valid boundary values are accepted (no test of an error is complete
// without the nearest value that is not one).
TEST_F(ApiErrors, BoundaryValuesAreAccepted) {
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0f);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 0.0f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
  glViewport(0, 0, 0, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glClear(0);
  glOrtho(-1, 1, -1, 1, 1, -1);   // n > f is allowed
  glFrustum(1, -1, 1, -1, 1, 2);  // l > r, b > t are allowed
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// The commands that are not vertex commands (§2.6.3): each one between Begin
// and End is INVALID_OPERATION and has no effect.
TEST_F(ApiErrors, NonVertexCommandsBetweenBeginAndEnd) {
  SetNonDefaultState();
  ASSERT_GL_ERROR(GL_NO_ERROR);
  const float m[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 1, 1, 1};
  const float v4[4] = {0.9f, 0.9f, 0.9f, 1.0f};
  float fout[4] = {7, 7, 7, 7};
  uint8_t pixels[4] = {7, 7, 7, 7};
  const std::vector<std::pair<const char*, std::function<void()>>> commands = {
      {"glMatrixMode", [] { glMatrixMode(GL_TEXTURE); }},
      {"glLoadIdentity", [] { glLoadIdentity(); }},
      {"glLoadMatrixf", [&] { glLoadMatrixf(m); }},
      {"glMultMatrixf", [&] { glMultMatrixf(m); }},
      {"glLoadTransposeMatrixf", [&] { glLoadTransposeMatrixf(m); }},
      {"glTranslatef", [] { glTranslatef(1, 1, 1); }},
      {"glRotatef", [] { glRotatef(30, 0, 0, 1); }},
      {"glScalef", [] { glScalef(2, 2, 2); }},
      {"glFrustum", [] { glFrustum(-1, 1, -1, 1, 1, 10); }},
      {"glOrtho", [] { glOrtho(-1, 1, -1, 1, -1, 1); }},
      {"glPushMatrix", [] { glPushMatrix(); }},
      {"glPopMatrix", [] { glPopMatrix(); }},
      {"glViewport", [] { glViewport(0, 0, 4, 4); }},
      {"glDepthRange", [] { glDepthRange(0.5, 0.6); }},
      {"glEnable", [] { glEnable(GL_DEPTH_TEST); }},
      {"glDisable", [] { glDisable(GL_LIGHTING); }},
      {"glIsEnabled", [] { glIsEnabled(GL_LIGHTING); }},
      {"glLightfv", [&] { glLightfv(GL_LIGHT2, GL_SPECULAR, v4); }},
      {"glLightf", [] { glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 3.0f); }},
      {"glLightModelfv", [&] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4); }},
      {"glLightModeli", [] { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); }},
      {"glColorMaterial", [] { glColorMaterial(GL_FRONT, GL_EMISSION); }},
      {"glShadeModel", [] { glShadeModel(GL_SMOOTH); }},
      {"glCullFace", [] { glCullFace(GL_BACK); }},
      {"glFrontFace", [] { glFrontFace(GL_CW); }},
      {"glDepthFunc", [] { glDepthFunc(GL_ALWAYS); }},
      {"glDepthMask", [] { glDepthMask(GL_FALSE); }},
      {"glColorMask", [] { glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); }},
      {"glClearColor", [] { glClearColor(1, 1, 1, 1); }},
      {"glClearDepth", [] { glClearDepth(0.25); }},
      {"glClear", [] { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }},
      {"glHint", [] { glHint(GL_FOG_HINT, GL_FASTEST); }},
      {"glPixelStorei", [] { glPixelStorei(GL_PACK_ALIGNMENT, 8); }},
      {"glReadPixels", [&] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels); }},
      {"glGetFloatv", [&] { glGetFloatv(GL_CURRENT_COLOR, fout); }},
      {"glGetLightfv", [&] { glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fout); }},
      {"glGetMaterialfv", [&] { glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fout); }},
      {"glGetString", [] { glGetString(GL_VENDOR); }},
      {"glGetError", [] { glGetError(); }},
      {"glBegin (nested)", [] { glBegin(GL_LINES); }},
      {"glFlush", [] { glFlush(); }},
      {"glFinish", [] { glFinish(); }},
      {"glRectf", [] { glRectf(-1, -1, 1, 1); }},
      {"glRasterPos3f", [] { glRasterPos3f(0.5f, 0.5f, 0.0f); }},
      {"glWindowPos2i", [] { glWindowPos2i(3, 4); }},
      {"glBitmap", [&] { glBitmap(8, 1, 0, 0, 5, 5, pixels); }},
  };
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  ASSERT_GL_ERROR(GL_NO_ERROR);
  const std::vector<uint8_t> pixels_before = buffer_;
  for (const auto& [name, call] : commands) {
    SCOPED_TRACE(name);
    const Snapshot before = TakeSnapshot();
    ASSERT_GL_ERROR(GL_NO_ERROR);
    glBegin(GL_POINTS);
    call();
    glEnd();  // still inside the first Begin: this End closes it without error
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_TRUE(SameState(before, TakeSnapshot()));
  }
  glFinish();
  EXPECT_EQ(buffer_, pixels_before);
  for (float f : fout) EXPECT_EQ(f, 7.0f);
  for (uint8_t p : pixels) EXPECT_EQ(p, 7);
}

// §2.6.3: the vertex commands are allowed between Begin and End.
TEST_F(ApiErrors, VertexCommandsBetweenBeginAndEndAreAllowed) {
  glBegin(GL_POINTS);
  glColor4f(0.5f, 0.25f, 0.125f, 1.0f);
  glNormal3f(1, 0, 0);
  glTexCoord2f(0.5f, 0.5f);
  glEdgeFlag(GL_FALSE);
  glIndexf(3.0f);
  glEnd();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetFloats(GL_CURRENT_COLOR, 4), (std::vector<float>{0.5f, 0.25f, 0.125f, 1.0f}));
  EXPECT_EQ(GetFloats(GL_CURRENT_NORMAL, 3), (std::vector<float>{1, 0, 0}));
  EXPECT_EQ(GetFloats(GL_CURRENT_TEXTURE_COORDS, 4), (std::vector<float>{0.5f, 0.5f, 0, 1}));
  GLboolean edge = GL_TRUE;
  glGetBooleanv(GL_EDGE_FLAG, &edge);
  EXPECT_EQ(edge, GL_FALSE);
}

// §2.6.3: End without Begin is INVALID_OPERATION.
TEST_F(ApiErrors, EndWithoutBegin) {
  const Snapshot before = TakeSnapshot();
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_TRUE(SameState(before, TakeSnapshot()));
  glBegin(GL_TRIANGLES);
  glEnd();
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// §2.6.3: a glBegin with a bad mode does not start a primitive, so what follows
// is outside Begin/End.
TEST_F(ApiErrors, FailedBeginStartsNothing) {
  glBegin(kBogus);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glMatrixMode(GL_PROJECTION);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_PROJECTION);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// §2.6.3: a nested Begin is an error and does not end or restart the primitive.
TEST_F(ApiErrors, NestedBeginKeepsTheOuterPrimitive) {
  glBegin(GL_TRIANGLES);
  glBegin(GL_POINTS);
  glEnable(GL_LIGHTING);  // still inside: INVALID_OPERATION again, but only the first is kept
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
  glEnd();  // the outer primitive was closed by the first End
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// §2.11.2: each stack overflows at its maximum depth and underflows at 1;
// the matrix and the depth are unchanged by the failed push or pop.
TEST_F(ApiErrors, MatrixStackOverflowAndUnderflow) {
  for (GLenum mode : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) {
    SCOPED_TRACE("mode 0x" + std::to_string(mode));
    const GLenum depth_name = mode == GL_MODELVIEW    ? GL_MODELVIEW_STACK_DEPTH
                              : mode == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH
                                                      : GL_TEXTURE_STACK_DEPTH;
    const GLenum max_name = mode == GL_MODELVIEW    ? GL_MAX_MODELVIEW_STACK_DEPTH
                            : mode == GL_PROJECTION ? GL_MAX_PROJECTION_STACK_DEPTH
                                                    : GL_MAX_TEXTURE_STACK_DEPTH;
    const GLenum matrix_name = mode == GL_MODELVIEW    ? GL_MODELVIEW_MATRIX
                               : mode == GL_PROJECTION ? GL_PROJECTION_MATRIX
                                                       : GL_TEXTURE_MATRIX;
    glMatrixMode(mode);
    const GLint max = GetInt(max_name);
    ASSERT_GE(max, 2);
    ASSERT_LE(max, 1024);

    // Underflow at depth 1.
    glTranslatef(5, 6, 7);
    const Mat16 base = GetMatrix(matrix_name);
    glPopMatrix();
    EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
    EXPECT_EQ(GetInt(depth_name), 1);
    EXPECT_EQ(GetMatrix(matrix_name), base);

    // Fill the stack, each level a different matrix.
    for (GLint d = 2; d <= max; ++d) {
      glPushMatrix();
      glTranslatef(1, 0, 0);
    }
    ASSERT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(GetInt(depth_name), max);
    const Mat16 top = GetMatrix(matrix_name);
    EXPECT_DOUBLE_EQ(top[12], 5.0 + (max - 1));
    glPushMatrix();
    EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
    EXPECT_EQ(GetInt(depth_name), max);
    EXPECT_EQ(GetMatrix(matrix_name), top);

    // Popping all the way restores the base matrix, then underflows again.
    for (GLint d = max; d > 1; --d) glPopMatrix();
    ASSERT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(GetMatrix(matrix_name), base);
    glPopMatrix();
    EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
    EXPECT_EQ(GetMatrix(matrix_name), base);
  }
}

// §2.5: the first error is kept until GetError reads it; later ones are lost.
TEST_F(ApiErrors, OnlyTheFirstErrorIsKept) {
  glMatrixMode(kBogus);      // INVALID_ENUM
  glViewport(0, 0, -1, -1);  // INVALID_VALUE
  glPopMatrix();             // STACK_UNDERFLOW
  glEnd();                   // INVALID_OPERATION
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glPopMatrix();
  glMatrixMode(kBogus);
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.5: commands that succeed after an error do their work; the flag stays.
TEST_F(ApiErrors, ErrorFlagDoesNotBlockLaterCommands) {
  glMatrixMode(kBogus);
  glMatrixMode(GL_PROJECTION);
  EXPECT_EQ(GetInt(GL_MATRIX_MODE), GL_PROJECTION);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

// A failed command changes nothing, even in part: a rejected glLightfv of a
// vector parameter leaves all of it, and a rejected glMaterial both faces.
TEST_F(ApiErrors, PartialChangesAreNotMade) {
  const float before_color[4] = {0.3f, 0.3f, 0.3f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, before_color);
  const Snapshot before = TakeSnapshot();
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 200.0f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glHint(GL_FOG_HINT, kBogus);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_TRUE(SameState(before, TakeSnapshot()));
}

// §2.11.1: a viewport wider than the maximum is clamped to it, not an error.
TEST_F(ApiErrors, HugeViewportIsClampedNotAnError) {
  const std::vector<GLint> max = GetInts(GL_MAX_VIEWPORT_DIMS, 2);
  glViewport(0, 0, std::numeric_limits<GLsizei>::max(), std::numeric_limits<GLsizei>::max());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  const std::vector<GLint> vp = GetInts(GL_VIEWPORT, 4);
  EXPECT_EQ(vp[2], max[0]);
  EXPECT_EQ(vp[3], max[1]);
}

}  // namespace
}  // namespace utahgl_test
