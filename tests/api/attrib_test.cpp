// §6.1.14: glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib
// through the public API: each group restores its state and only its state,
// the stacks' limits and errors, and display lists (§5.4).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

// One piece of state: a command that changes it, a query that reads it and
// the groups it belongs to (0: none).
struct Probe {
  const char* name;
  GLbitfield groups;
  std::function<void()> change;
  std::function<std::vector<float>()> read;
};

std::vector<float> Light(GLenum light, GLenum pname) {
  std::vector<float> v(4, -1.0f);
  glGetLightfv(light, pname, v.data());
  return v;
}

std::vector<float> MaterialOf(GLenum face, GLenum pname) {
  std::vector<float> v(4, -1.0f);
  glGetMaterialfv(face, pname, v.data());
  return v;
}

std::vector<float> MapOrder(GLenum target) {
  std::vector<float> v(2, -1.0f);
  glGetMapfv(target, GL_ORDER, v.data());
  return v;
}

std::function<std::vector<float>()> Get(GLenum pname, int n) {
  return [=] { return GetFloats(pname, n); };
}

const float kControlPoints[] = {0, 0, 0, 1, 1, 0, 2, 0, 1};

// In order: the changes run one after another, the matrix ones first.
const std::vector<Probe>& ServerProbes() {
  static const std::vector<Probe> p = {
      {"unpack alignment", 0, [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 1); },
       Get(GL_UNPACK_ALIGNMENT, 1)},
      {"color array", 0, [] { glEnableClientState(GL_COLOR_ARRAY); }, Get(GL_COLOR_ARRAY, 1)},
      {"current color", GL_CURRENT_BIT, [] { glColor4f(0.25f, 0.5f, 0.75f, 1.0f); },
       Get(GL_CURRENT_COLOR, 4)},
      {"secondary color", GL_CURRENT_BIT, [] { glSecondaryColor3f(0.5f, 0.5f, 0.5f); },
       Get(GL_CURRENT_SECONDARY_COLOR, 4)},
      {"normal", GL_CURRENT_BIT, [] { glNormal3f(1, 0, 0); }, Get(GL_CURRENT_NORMAL, 3)},
      {"edge flag", GL_CURRENT_BIT, [] { glEdgeFlag(GL_FALSE); }, Get(GL_EDGE_FLAG, 1)},
      {"raster position", GL_CURRENT_BIT, [] { glRasterPos2f(0.5f, 0.25f); },
       Get(GL_CURRENT_RASTER_POSITION, 4)},
      {"raster color", GL_CURRENT_BIT, [] {}, Get(GL_CURRENT_RASTER_COLOR, 4)},
      {"normalize", GL_TRANSFORM_BIT | GL_ENABLE_BIT, [] { glEnable(GL_NORMALIZE); },
       Get(GL_NORMALIZE, 1)},
      {"rescale normal", GL_TRANSFORM_BIT | GL_ENABLE_BIT, [] { glEnable(GL_RESCALE_NORMAL); },
       Get(GL_RESCALE_NORMAL, 1)},
      {"viewport", GL_VIEWPORT_BIT, [] { glViewport(1, 2, 3, 4); }, Get(GL_VIEWPORT, 4)},
      {"depth range", GL_VIEWPORT_BIT, [] { glDepthRange(0.25, 0.75); }, Get(GL_DEPTH_RANGE, 2)},
      {"lighting", GL_LIGHTING_BIT | GL_ENABLE_BIT, [] { glEnable(GL_LIGHTING); },
       Get(GL_LIGHTING, 1)},
      {"light4", GL_LIGHTING_BIT | GL_ENABLE_BIT, [] { glEnable(GL_LIGHT4); }, Get(GL_LIGHT4, 1)},
      {"light2 diffuse", GL_LIGHTING_BIT,
       [] {
         const float d[] = {0.1f, 0.2f, 0.3f, 0.4f};
         glLightfv(GL_LIGHT2, GL_DIFFUSE, d);
       },
       [] { return Light(GL_LIGHT2, GL_DIFFUSE); }},
      {"light0 spot cutoff", GL_LIGHTING_BIT, [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45); },
       [] { return Light(GL_LIGHT0, GL_SPOT_CUTOFF); }},
      {"back shininess", GL_LIGHTING_BIT, [] { glMaterialf(GL_BACK, GL_SHININESS, 20); },
       [] { return MaterialOf(GL_BACK, GL_SHININESS); }},
      {"two side", GL_LIGHTING_BIT, [] { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); },
       Get(GL_LIGHT_MODEL_TWO_SIDE, 1)},
      {"color control", GL_LIGHTING_BIT,
       [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); },
       Get(GL_LIGHT_MODEL_COLOR_CONTROL, 1)},
      {"color material", GL_LIGHTING_BIT | GL_ENABLE_BIT, [] { glEnable(GL_COLOR_MATERIAL); },
       Get(GL_COLOR_MATERIAL, 1)},
      {"color material mode", GL_LIGHTING_BIT, [] { glColorMaterial(GL_BACK, GL_EMISSION); },
       Get(GL_COLOR_MATERIAL_PARAMETER, 1)},
      {"shade model", GL_LIGHTING_BIT, [] { glShadeModel(GL_FLAT); }, Get(GL_SHADE_MODEL, 1)},
      {"color sum", GL_FOG_BIT | GL_ENABLE_BIT, [] { glEnable(GL_COLOR_SUM); },
       Get(GL_COLOR_SUM, 1)},
      {"cull face", GL_POLYGON_BIT | GL_ENABLE_BIT, [] { glEnable(GL_CULL_FACE); },
       Get(GL_CULL_FACE, 1)},
      {"cull face mode", GL_POLYGON_BIT, [] { glCullFace(GL_FRONT); }, Get(GL_CULL_FACE_MODE, 1)},
      {"front face", GL_POLYGON_BIT, [] { glFrontFace(GL_CW); }, Get(GL_FRONT_FACE, 1)},
      {"depth test", GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT, [] { glEnable(GL_DEPTH_TEST); },
       Get(GL_DEPTH_TEST, 1)},
      {"depth func", GL_DEPTH_BUFFER_BIT, [] { glDepthFunc(GL_GREATER); }, Get(GL_DEPTH_FUNC, 1)},
      {"depth mask", GL_DEPTH_BUFFER_BIT, [] { glDepthMask(GL_FALSE); },
       Get(GL_DEPTH_WRITEMASK, 1)},
      {"clear depth", GL_DEPTH_BUFFER_BIT, [] { glClearDepth(0.5); }, Get(GL_DEPTH_CLEAR_VALUE, 1)},
      {"draw buffer", GL_COLOR_BUFFER_BIT, [] { glDrawBuffer(GL_NONE); }, Get(GL_DRAW_BUFFER, 1)},
      {"read buffer", GL_PIXEL_MODE_BIT, [] { glReadBuffer(GL_LEFT); }, Get(GL_READ_BUFFER, 1)},
      {"clear accum", GL_ACCUM_BUFFER_BIT, [] { glClearAccum(0.5f, -0.25f, 0, 1); },
       Get(GL_ACCUM_CLEAR_VALUE, 4)},
      {"clear color", GL_COLOR_BUFFER_BIT, [] { glClearColor(1, 0.5f, 0, 1); },
       Get(GL_COLOR_CLEAR_VALUE, 4)},
      {"color mask", GL_COLOR_BUFFER_BIT, [] { glColorMask(1, 0, 1, 0); },
       Get(GL_COLOR_WRITEMASK, 4)},
      {"dither", GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT, [] { glDisable(GL_DITHER); },
       Get(GL_DITHER, 1)},
      {"multisample", GL_MULTISAMPLE_BIT | GL_ENABLE_BIT, [] { glDisable(GL_MULTISAMPLE); },
       Get(GL_MULTISAMPLE, 1)},
      {"sample coverage", GL_MULTISAMPLE_BIT | GL_ENABLE_BIT, [] { glEnable(GL_SAMPLE_COVERAGE); },
       Get(GL_SAMPLE_COVERAGE, 1)},
      {"sample coverage value", GL_MULTISAMPLE_BIT, [] { glSampleCoverage(0.5f, GL_TRUE); },
       Get(GL_SAMPLE_COVERAGE_VALUE, 1)},
      {"sample coverage invert", GL_MULTISAMPLE_BIT, [] {}, Get(GL_SAMPLE_COVERAGE_INVERT, 1)},
      {"fog hint", GL_HINT_BIT, [] { glHint(GL_FOG_HINT, GL_NICEST); }, Get(GL_FOG_HINT, 1)},
      {"map1 vertex3 order", GL_EVAL_BIT,
       [] { glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, kControlPoints); },
       [] { return MapOrder(GL_MAP1_VERTEX_3); }},
      {"map grid 1", GL_EVAL_BIT, [] { glMapGrid1f(5, 0, 2); }, Get(GL_MAP1_GRID_SEGMENTS, 1)},
      {"map2 vertex4", GL_EVAL_BIT | GL_ENABLE_BIT, [] { glEnable(GL_MAP2_VERTEX_4); },
       Get(GL_MAP2_VERTEX_4, 1)},
      {"auto normal", GL_EVAL_BIT | GL_ENABLE_BIT, [] { glEnable(GL_AUTO_NORMAL); },
       Get(GL_AUTO_NORMAL, 1)},
      {"list base", GL_LIST_BIT, [] { glListBase(7); }, Get(GL_LIST_BASE, 1)},
      {"pixel zoom", GL_PIXEL_MODE_BIT, [] { glPixelZoom(2.0f, -3.0f); }, Get(GL_ZOOM_X, 1)},
      {"red scale", GL_PIXEL_MODE_BIT, [] { glPixelTransferf(GL_RED_SCALE, 0.5f); },
       Get(GL_RED_SCALE, 1)},
      {"index shift", GL_PIXEL_MODE_BIT, [] { glPixelTransferi(GL_INDEX_SHIFT, 3); },
       Get(GL_INDEX_SHIFT, 1)},
      {"pixel map size", 0, [] { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, kControlPoints); },
       Get(GL_PIXEL_MAP_R_TO_R_SIZE, 1)},
      // Last: the translation would move the raster position outside the view volume,
      // and the matrix mode send it to another matrix.
      {"modelview", 0, [] { glTranslatef(1, 2, 3); }, Get(GL_MODELVIEW_MATRIX, 16)},
      {"matrix mode", GL_TRANSFORM_BIT, [] { glMatrixMode(GL_TEXTURE); }, Get(GL_MATRIX_MODE, 1)},
  };
  return p;
}

GLuint g_buffer = 0;
const float kArray[12] = {};

const std::vector<Probe>& ClientProbes() {
  static const std::vector<Probe> p = {
      {"current color", 0, [] { glColor3f(0, 1, 0); }, Get(GL_CURRENT_COLOR, 4)},
      {"lighting", 0, [] { glEnable(GL_LIGHTING); }, Get(GL_LIGHTING, 1)},
      {"pack alignment", GL_CLIENT_PIXEL_STORE_BIT, [] { glPixelStorei(GL_PACK_ALIGNMENT, 2); },
       Get(GL_PACK_ALIGNMENT, 1)},
      {"unpack row length", GL_CLIENT_PIXEL_STORE_BIT,
       [] { glPixelStorei(GL_UNPACK_ROW_LENGTH, 9); }, Get(GL_UNPACK_ROW_LENGTH, 1)},
      {"unpack lsb first", GL_CLIENT_PIXEL_STORE_BIT, [] { glPixelStorei(GL_UNPACK_LSB_FIRST, 1); },
       Get(GL_UNPACK_LSB_FIRST, 1)},
      {"color array", GL_CLIENT_VERTEX_ARRAY_BIT, [] { glEnableClientState(GL_COLOR_ARRAY); },
       Get(GL_COLOR_ARRAY, 1)},
      {"vertex pointer stride", GL_CLIENT_VERTEX_ARRAY_BIT,
       [] { glVertexPointer(2, GL_FLOAT, 8, kArray); }, Get(GL_VERTEX_ARRAY_STRIDE, 1)},
      {"array buffer", GL_CLIENT_VERTEX_ARRAY_BIT, [] { glBindBuffer(GL_ARRAY_BUFFER, g_buffer); },
       Get(GL_ARRAY_BUFFER_BINDING, 1)},
      {"normal array buffer", GL_CLIENT_VERTEX_ARRAY_BIT,
       [] { glNormalPointer(GL_FLOAT, 0, nullptr); }, Get(GL_NORMAL_ARRAY_BUFFER_BINDING, 1)},
      {"element array buffer", GL_CLIENT_VERTEX_ARRAY_BIT,
       [] { glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g_buffer); },
       Get(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1)},
  };
  return p;
}

struct Group {
  GLbitfield bit;
  const char* name;
};

std::ostream& operator<<(std::ostream& os, const Group& g) { return os << g.name; }

#define UTAHGL_GROUP(bit) \
  Group { bit, #bit }

// Pushes the group, runs every change, pops: the probes of the group are back,
// every other one keeps its change (and each change did change something).
class PushedGroup : public GLTest, public ::testing::WithParamInterface<Group> {
 protected:
  void Check(const std::vector<Probe>& probes, const std::function<void(GLbitfield)>& push,
             const std::function<void()>& pop) {
    const GLbitfield mask = GetParam().bit;
    std::vector<std::vector<float>> before, changed;
    for (const Probe& p : probes) before.push_back(p.read());
    push(mask);
    ASSERT_GL_ERROR(GL_NO_ERROR);
    for (const Probe& p : probes) p.change();
    for (const Probe& p : probes) changed.push_back(p.read());
    ASSERT_GL_ERROR(GL_NO_ERROR);
    pop();
    ASSERT_GL_ERROR(GL_NO_ERROR);
    for (size_t i = 0; i < probes.size(); ++i) {
      EXPECT_NE(before[i], changed[i]) << probes[i].name << " did not change";
      const bool restored = (probes[i].groups & mask) != 0;
      EXPECT_EQ(probes[i].read(), restored ? before[i] : changed[i]) << probes[i].name;
    }
  }
};

class PushedServerGroup : public PushedGroup {};
class PushedClientGroup : public PushedGroup {};

TEST_P(PushedServerGroup, RestoresItsStateOnly) {
  Check(ServerProbes(), glPushAttrib, glPopAttrib);
}

TEST_P(PushedClientGroup, RestoresItsStateOnly) {
  glGenBuffers(1, &g_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, g_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, 0);  // named and made: a binding to restore
  Check(ClientProbes(), glPushClientAttrib, glPopClientAttrib);
}

INSTANTIATE_TEST_SUITE_P(
    Groups, PushedServerGroup,
    ::testing::Values(UTAHGL_GROUP(GL_CURRENT_BIT), UTAHGL_GROUP(GL_POINT_BIT),
                      UTAHGL_GROUP(GL_LINE_BIT), UTAHGL_GROUP(GL_POLYGON_BIT),
                      UTAHGL_GROUP(GL_POLYGON_STIPPLE_BIT), UTAHGL_GROUP(GL_PIXEL_MODE_BIT),
                      UTAHGL_GROUP(GL_LIGHTING_BIT), UTAHGL_GROUP(GL_FOG_BIT),
                      UTAHGL_GROUP(GL_DEPTH_BUFFER_BIT), UTAHGL_GROUP(GL_ACCUM_BUFFER_BIT),
                      UTAHGL_GROUP(GL_STENCIL_BUFFER_BIT), UTAHGL_GROUP(GL_VIEWPORT_BIT),
                      UTAHGL_GROUP(GL_TRANSFORM_BIT), UTAHGL_GROUP(GL_ENABLE_BIT),
                      UTAHGL_GROUP(GL_COLOR_BUFFER_BIT), UTAHGL_GROUP(GL_HINT_BIT),
                      UTAHGL_GROUP(GL_EVAL_BIT), UTAHGL_GROUP(GL_LIST_BIT),
                      UTAHGL_GROUP(GL_TEXTURE_BIT), UTAHGL_GROUP(GL_SCISSOR_BIT),
                      UTAHGL_GROUP(GL_MULTISAMPLE_BIT), UTAHGL_GROUP(GL_ALL_ATTRIB_BITS)),
    [](const auto& info) { return std::string(info.param.name).substr(3); });

INSTANTIATE_TEST_SUITE_P(Groups, PushedClientGroup,
                         ::testing::Values(UTAHGL_GROUP(GL_CLIENT_PIXEL_STORE_BIT),
                                           UTAHGL_GROUP(GL_CLIENT_VERTEX_ARRAY_BIT),
                                           UTAHGL_GROUP(GL_CLIENT_ALL_ATTRIB_BITS)),
                         [](const auto& info) { return std::string(info.param.name).substr(3); });
#undef UTAHGL_GROUP

class Attrib : public GLTest {};

TEST_F(Attrib, StacksStartEmptyWithTheirLimits) {
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 0);
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
  EXPECT_GE(GetInt(GL_MAX_ATTRIB_STACK_DEPTH), 16);
  EXPECT_GE(GetInt(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.14: pushing a full stack is STACK_OVERFLOW, popping an empty one
// STACK_UNDERFLOW; neither changes the stack or the state.
TEST_F(Attrib, ServerStackOverflowAndUnderflow) {
  const GLint max = GetInt(GL_MAX_ATTRIB_STACK_DEPTH);
  for (GLint i = 0; i < max; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), max);
  glShadeModel(GL_FLAT);
  glPushAttrib(GL_LIGHTING_BIT);
  EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), max);
  glPopAttrib();  // the entry pushed last is the one from before FLAT
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_SMOOTH);
  for (GLint i = 1; i < max; ++i) glPopAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glShadeModel(GL_FLAT);
  glPopAttrib();
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 0);
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_FLAT);
}

TEST_F(Attrib, ClientStackOverflowAndUnderflow) {
  const GLint max = GetInt(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH);
  for (GLint i = 0; i < max; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), max);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), max);
  for (GLint i = 0; i < max; ++i) glPopClientAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPopClientAttrib();
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
  EXPECT_EQ(GetInt(GL_PACK_ALIGNMENT), 8);
}

// The two stacks are separate: the server one holds no client entry.
TEST_F(Attrib, ServerAndClientStacksAreSeparate) {
  glPushAttrib(GL_CURRENT_BIT);
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
  glPopClientAttrib();
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 1);
}

// §2.6.3: none of the four is allowed between Begin and End (and GetError
// itself is not, so each is checked after End).
TEST_F(Attrib, InsideBeginEndIsInvalidOperation) {
  glPushAttrib(GL_CURRENT_BIT);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  const std::pair<const char*, std::function<void()>> commands[] = {
      {"glPushAttrib", [] { glPushAttrib(GL_CURRENT_BIT); }},
      {"glPopAttrib", [] { glPopAttrib(); }},
      {"glPushClientAttrib", [] { glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); }},
      {"glPopClientAttrib", [] { glPopClientAttrib(); }},
  };
  for (const auto& [name, command] : commands) {
    glBegin(GL_POINTS);
    command();
    glEnd();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION) << name;
    EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 1) << name;
    EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 1) << name;
  }
}

// Entries pop in the reverse order, each with its own mask.
TEST_F(Attrib, NestedPushesPopInReverse) {
  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_FLAT);
  glDepthFunc(GL_EQUAL);
  glPushAttrib(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_ALWAYS);
  glPopAttrib();
  EXPECT_EQ(GetInt(GL_DEPTH_FUNC), GL_EQUAL);
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_FLAT);
  glPopAttrib();
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(GetInt(GL_DEPTH_FUNC), GL_EQUAL);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Table 6.11: light positions are kept in eye coordinates, so a pop puts back
// the saved eye position whatever the modelview matrix is now.
TEST_F(Attrib, LightPositionComesBackInEyeCoordinates) {
  const float p[] = {1, 2, 3, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, p);
  glPushAttrib(GL_LIGHTING_BIT);
  glTranslatef(10, 0, 0);
  glLightfv(GL_LIGHT1, GL_POSITION, p);
  EXPECT_EQ(Light(GL_LIGHT1, GL_POSITION), (std::vector<float>{11, 2, 3, 1}));
  glPopAttrib();
  EXPECT_EQ(Light(GL_LIGHT1, GL_POSITION), (std::vector<float>{1, 2, 3, 1}));
}

// The evaluator group restores the control points themselves.
TEST_F(Attrib, EvalBitRestoresControlPoints) {
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, kControlPoints);
  glPushAttrib(GL_EVAL_BIT);
  const float other[] = {5, 5, 5, 6, 6, 6};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, other);
  glPopAttrib();
  std::vector<float> v(9, -1.0f);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, v.data());
  EXPECT_EQ(v, std::vector<float>(std::begin(kControlPoints), std::end(kControlPoints)));
}

// §5.4: PushAttrib and PopAttrib are compiled and run when the list runs.
TEST_F(Attrib, ServerCommandsAreCompiled) {
  glNewList(1, GL_COMPILE);
  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_FLAT);
  glEndList();
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 0);
  glNewList(2, GL_COMPILE);
  glPopAttrib();
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);  // the underflow is the list's, when it runs
  glCallList(1);
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 1);
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_FLAT);
  glCallList(2);
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 0);
  EXPECT_EQ(GetInt(GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glCallList(2);
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
}

TEST_F(Attrib, CompileAndExecuteRunsThemToo) {
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(1, 0, 0);
  glPopAttrib();
  glEndList();
  EXPECT_EQ(GetFloats(GL_CURRENT_COLOR, 4), (std::vector<float>{1, 1, 1, 1}));
  EXPECT_EQ(GetInt(GL_ATTRIB_STACK_DEPTH), 0);
  glColor3f(0, 0, 1);
  glCallList(1);
  EXPECT_EQ(GetFloats(GL_CURRENT_COLOR, 4), (std::vector<float>{0, 0, 1, 1}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// A list that pops CURRENT_BIT between its vertices: the later vertices take
// the restored colour, as they do executed at once.
TEST_F(Attrib, PopInsideAListRestoresTheCurrentColourForLaterVertices) {
  glNewList(1, GL_COMPILE);
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(1, 0, 0);
  glPopAttrib();
  glBegin(GL_POINTS);
  glVertex2f(-1 + 1.0f / 32, -1 + 1.0f / 32);  // the centre of pixel (0, 0)
  glEnd();
  glEndList();
  glColor3f(0, 1, 0);
  glCallList(1);
  EXPECT_EQ(Pixel(0, 0), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §5.4: the client commands are not compiled: they run at once.
TEST_F(Attrib, ClientCommandsExecuteWhileCompiling) {
  glNewList(1, GL_COMPILE);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glEndList();
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
  glCallList(1);
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
  glPopClientAttrib();
  EXPECT_EQ(GetInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.9: deleting a buffer unbinds it from the saved client state too, so a pop
// does not bind a name that is no longer a buffer.
TEST_F(Attrib, DeletedBufferIsUnboundInTheSavedClientState) {
  GLuint name = 0;
  glGenBuffers(1, &name);
  glBindBuffer(GL_ARRAY_BUFFER, name);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, name);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glDeleteBuffers(1, &name);
  glPopClientAttrib();
  EXPECT_EQ(GetInt(GL_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(GetInt(GL_ELEMENT_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// What a pop restores is what draws: lighting pushed off, turned on, popped.
TEST_F(Attrib, DrawingUsesTheRestoredState) {
  glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
  glEnable(GL_LIGHTING);  // black: light 0 is off
  glPopAttrib();
  glColor3f(1, 1, 0);
  glRectf(-1, -1, 1, 1);
  EXPECT_EQ(Pixel(5, 5), (std::array<uint8_t, 4>{255, 255, 0, 255}));
}

}  // namespace
}  // namespace utahgl_test
