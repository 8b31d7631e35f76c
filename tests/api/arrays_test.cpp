// §2.8: client-side vertex arrays. Array draws run the pipeline glEnd runs, so
// each one must give exactly the pixels of the equivalent glBegin/glEnd code.
#include <cstring>
#include <functional>
#include <limits>
#include <type_traits>
#include <vector>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

class ApiArrays : public GLTest {
 public:
  // Renders `draw` from a cleared buffer and reset current values; returns the pixels.
  std::vector<uint8_t> Render(const std::function<void()>& draw) {
    glClearColor(0.2f, 0.2f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    draw();
    EXPECT_GL_ERROR(GL_NO_ERROR);
    return {buffer_.begin(), buffer_.begin() + kWidth * kHeight * 4};
  }

  // Something was drawn: not every pixel is the background.
  static bool Drawn(const std::vector<uint8_t>& px) {
    for (size_t i = 0; i < px.size(); i += 4)
      if (px[i] != 51 || px[i + 2] != 102) return true;
    return false;
  }

  void ExpectSame(const std::function<void()>& immediate, const std::function<void()>& arrays) {
    const std::vector<uint8_t> a = Render(immediate);
    const std::vector<uint8_t> b = Render(arrays);
    EXPECT_TRUE(Drawn(a));
    EXPECT_TRUE(a == b);
  }

 protected:
  void TearDown() override {
    for (GLenum a : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                     GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY})
      glDisableClientState(a);
    GLTest::TearDown();
  }
};

// A fan of four triangles with integer positions and distinct colours.
const float kPos[6][3] = {{16, 16, 0}, {2, 2, 0}, {30, 3, 0}, {29, 30, 0}, {3, 29, 0}, {2, 2, 0}};
const float kCol[6][4] = {{1, 1, 1, 1}, {1, 0, 0, 1},    {0, 1, 0, 1},
                          {0, 0, 1, 1}, {1, 1, 0, 0.5f}, {1, 0, 0, 1}};
const float kNrm[6][3] = {{0, 0, 1},          {-0.6f, -0.6f, 0.5f}, {0.6f, -0.6f, 0.5f},
                          {0.6f, 0.6f, 0.5f}, {-0.6f, 0.6f, 0.5f},  {-0.6f, -0.6f, 0.5f}};

void ImmediateFan(int first, int n) {
  glBegin(GL_TRIANGLE_FAN);
  for (int i = first; i < first + n; ++i) {
    glColor4fv(kCol[i]);
    glNormal3fv(kNrm[i]);
    glVertex3fv(kPos[i]);
  }
  glEnd();
}

void FanArrays() {
  glVertexPointer(3, GL_FLOAT, 0, kPos);
  glColorPointer(4, GL_FLOAT, 0, kCol);
  glNormalPointer(GL_FLOAT, 0, kNrm);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
}

void Light() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
}

// Tables 6.6-6.7: defaults.
TEST_F(ApiArrays, Defaults) {
  for (GLenum a : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                   GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY})
    EXPECT_EQ(glIsEnabled(a), GL_FALSE);
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_SIZE), 4);
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_STRIDE), 0);
  EXPECT_EQ(GetInt(GL_NORMAL_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(GetInt(GL_NORMAL_ARRAY_STRIDE), 0);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_SIZE), 4);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_STRIDE), 0);
  EXPECT_EQ(GetInt(GL_TEXTURE_COORD_ARRAY_SIZE), 4);
  EXPECT_EQ(GetInt(GL_TEXTURE_COORD_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(GetInt(GL_TEXTURE_COORD_ARRAY_STRIDE), 0);
  EXPECT_EQ(GetInt(GL_EDGE_FLAG_ARRAY_STRIDE), 0);
  EXPECT_EQ(GetInt(GL_INDEX_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(GetInt(GL_INDEX_ARRAY_STRIDE), 0);
  EXPECT_GT(GetInt(GL_MAX_ELEMENTS_VERTICES), 0);
  EXPECT_GT(GetInt(GL_MAX_ELEMENTS_INDICES), 0);
  for (GLenum p :
       {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
        GL_TEXTURE_COORD_ARRAY_POINTER, GL_EDGE_FLAG_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER}) {
    void* ptr = &ptr;
    glGetPointerv(p, &ptr);
    EXPECT_EQ(ptr, nullptr);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiArrays, PointerStateIsQueryable) {
  static const short data[8] = {};
  glColorPointer(3, GL_UNSIGNED_SHORT, 12, data);
  glEnableClientState(GL_COLOR_ARRAY);
  EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), GL_TRUE);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_SIZE), 3);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_SHORT);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_STRIDE), 12);
  void* ptr = nullptr;
  glGetPointerv(GL_COLOR_ARRAY_POINTER, &ptr);
  EXPECT_EQ(ptr, data);
  glDisableClientState(GL_COLOR_ARRAY);
  EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), GL_FALSE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.8 and table 2.4: sizes, types and strides each pointer command accepts.
TEST_F(ApiArrays, PointerErrors) {
  static const float d[4] = {};
  glVertexPointer(1, GL_FLOAT, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glVertexPointer(5, GL_FLOAT, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glVertexPointer(3, GL_FLOAT, -1, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glVertexPointer(3, GL_UNSIGNED_BYTE, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glVertexPointer(3, GL_BYTE, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glNormalPointer(GL_UNSIGNED_BYTE, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glNormalPointer(GL_FLOAT, -4, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glColorPointer(2, GL_FLOAT, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glColorPointer(4, GL_2_BYTES, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexCoordPointer(0, GL_FLOAT, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glTexCoordPointer(2, GL_UNSIGNED_SHORT, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glIndexPointer(GL_BYTE, 0, d);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glIndexPointer(GL_UNSIGNED_BYTE, -1, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glEdgeFlagPointer(-1, d);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  // Failed calls changed nothing.
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_SIZE), 4);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_TYPE), GL_FLOAT);
  // Every size and type table 2.4 allows is accepted.
  for (GLint s : {2, 3, 4})
    for (GLenum t : {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}) glVertexPointer(s, t, 0, d);
  for (GLenum t : {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}) glNormalPointer(t, 0, d);
  for (GLint s : {3, 4})
    for (GLenum t : {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                     GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE})
      glColorPointer(s, t, 0, d);
  for (GLint s : {1, 2, 3, 4})
    for (GLenum t : {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}) glTexCoordPointer(s, t, 0, d);
  for (GLenum t : {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})
    glIndexPointer(t, 0, d);
  glEdgeFlagPointer(0, d);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.8: the arrays are client state, not capabilities (glEnable of them is
// Mesa's leniency: tests/api/leniency_test.cpp).
TEST_F(ApiArrays, ClientStateErrors) {
  glEnableClientState(GL_LIGHTING);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDisableClientState(GL_DEPTH_TEST);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  void* ptr = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY, &ptr);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(ApiArrays, DrawErrors) {
  static const GLubyte idx[3] = {0, 1, 2};
  FanArrays();
  glDrawArrays(GL_POLYGON + 1, 0, 3);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDrawArrays(GL_TRIANGLES, 0, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glDrawElements(GL_TRIANGLES, 3, GL_BYTE, idx);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDrawElements(0x1234, 3, GL_UNSIGNED_BYTE, idx);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_BYTE, idx);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_BYTE, idx);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  const GLint first[1] = {0};
  const GLsizei bad[1] = {-1};
  glMultiDrawArrays(GL_TRIANGLES, first, bad, 1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMultiDrawArrays(GL_TRIANGLES, first, bad, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  const void* ptrs[1] = {idx};
  glMultiDrawElements(GL_TRIANGLES, bad, GL_UNSIGNED_BYTE, ptrs, 1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glMultiDrawElements(GL_TRIANGLES, bad, GL_SHORT, ptrs, 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glInterleavedArrays(GL_FLOAT, 0, kPos);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glInterleavedArrays(GL_V3F, -1, kPos);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  // §2.6.3: between Begin and End.
  glBegin(GL_TRIANGLES);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glBegin(GL_TRIANGLES);
  glVertexPointer(3, GL_FLOAT, 0, kPos);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  // Nothing was drawn by the failed calls.
  for (uint8_t b : buffer_) ASSERT_EQ(b, kCanary);
}

// Count 0, a disabled vertex array or an enabled array with a null pointer draws nothing.
TEST_F(ApiArrays, NothingToDraw) {
  const std::vector<uint8_t> empty = Render([] {});
  EXPECT_EQ(Render([] {
              FanArrays();
              glDrawArrays(GL_TRIANGLE_FAN, 0, 0);
            }),
            empty);
  EXPECT_EQ(Render([] {
              FanArrays();
              glDisableClientState(GL_VERTEX_ARRAY);
              glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
            }),
            empty);
  EXPECT_EQ(Render([] {
              FanArrays();
              glColorPointer(4, GL_FLOAT, 0, nullptr);
              glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
              glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, nullptr);
              glBegin(GL_TRIANGLES);
              for (int i = 0; i < 3; ++i) glArrayElement(i);
              glEnd();
            }),
            empty);
  EXPECT_TRUE(GuardIntact());
}

TEST_F(ApiArrays, DrawArraysMatchesImmediate) {
  ExpectSame([] { ImmediateFan(0, 6); },
             [] {
               FanArrays();
               glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
             });
  ExpectSame(
      [] {
        Light();
        ImmediateFan(1, 4);
      },
      [] {
        Light();
        FanArrays();
        glDrawArrays(GL_TRIANGLE_FAN, 1, 4);
      });
}

// Disabled arrays take the current values.
TEST_F(ApiArrays, DisabledArraysUseCurrentValues) {
  ExpectSame(
      [] {
        glColor3f(0.3f, 0.7f, 0.1f);
        glBegin(GL_TRIANGLE_FAN);
        for (const auto& p : kPos) glVertex3fv(p);
        glEnd();
      },
      [] {
        glColor3f(0.3f, 0.7f, 0.1f);
        glVertexPointer(3, GL_FLOAT, 0, kPos);
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
      });
}

TEST_F(ApiArrays, DrawElementsMatchesImmediate) {
  static const GLubyte ub[6] = {0, 1, 2, 0, 3, 4};
  static const GLushort us[6] = {0, 1, 2, 0, 3, 4};
  static const GLuint ui[6] = {0, 1, 2, 0, 3, 4};
  auto immediate = [] {
    Light();
    glBegin(GL_TRIANGLES);
    for (int i : {0, 1, 2, 0, 3, 4}) {
      glColor4fv(kCol[i]);
      glNormal3fv(kNrm[i]);
      glVertex3fv(kPos[i]);
    }
    glEnd();
  };
  ExpectSame(immediate, [] {
    Light();
    FanArrays();
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, ub);
  });
  ExpectSame(immediate, [] {
    Light();
    FanArrays();
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, us);
  });
  ExpectSame(immediate, [] {
    Light();
    FanArrays();
    glDrawRangeElements(GL_TRIANGLES, 0, 4, 6, GL_UNSIGNED_INT, ui);
  });
}

TEST_F(ApiArrays, ArrayElementBetweenBeginEndMatchesImmediate) {
  ExpectSame(
      [] {
        Light();
        ImmediateFan(0, 6);
      },
      [] {
        Light();
        FanArrays();
        glBegin(GL_TRIANGLE_FAN);
        for (int i = 0; i < 6; ++i) glArrayElement(i);
        glEnd();
      });
}

// §2.8 (1.4): MultiDraw* are the draws one after the other.
TEST_F(ApiArrays, MultiDrawMatchesImmediate) {
  auto immediate = [] {
    ImmediateFan(0, 3);
    ImmediateFan(2, 4);
  };
  ExpectSame(immediate, [] {
    FanArrays();
    const GLint first[3] = {0, 0, 2};
    const GLsizei count[3] = {3, 0, 4};
    glMultiDrawArrays(GL_TRIANGLE_FAN, first, count, 3);
  });
  ExpectSame(immediate, [] {
    FanArrays();
    static const GLushort a[3] = {0, 1, 2}, b[4] = {2, 3, 4, 5};
    const GLsizei count[2] = {3, 4};
    const void* indices[2] = {a, b};
    glMultiDrawElements(GL_TRIANGLE_FAN, count, GL_UNSIGNED_SHORT, indices, 2);
  });
}

// Strided arrays: one struct per vertex, padding between the fields.
TEST_F(ApiArrays, StridedArrays) {
  struct V {
    double pad0;
    float pos[3];
    GLubyte color[4];
    short pad1;
    GLshort tex[2];
  };
  static V v[6];
  for (int i = 0; i < 6; ++i) {
    std::memcpy(v[i].pos, kPos[i], sizeof v[i].pos);
    for (int c = 0; c < 4; ++c) v[i].color[c] = static_cast<GLubyte>(kCol[i][c] * 200 + 20);
    v[i].tex[0] = static_cast<GLshort>(i);
    v[i].tex[1] = 1;
  }
  ExpectSame(
      [] {
        glBegin(GL_TRIANGLE_FAN);
        for (const V& x : v) {
          glTexCoord2sv(x.tex);
          glColor4ubv(x.color);
          glVertex3fv(x.pos);
        }
        glEnd();
      },
      [] {
        glVertexPointer(3, GL_FLOAT, sizeof(V), &v[0].pos);
        glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(V), &v[0].color);
        glTexCoordPointer(2, GL_SHORT, sizeof(V), &v[0].tex);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
      });
  float t[4];
  glTexCoord4f(0, 0, 0, 0);
  glBegin(GL_POINTS);
  glArrayElement(3);
  glEnd();
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  EXPECT_EQ(t[0], 3.0f);
  EXPECT_EQ(t[1], 1.0f);
  EXPECT_EQ(t[2], 0.0f);
  EXPECT_EQ(t[3], 1.0f);
}

// Every vertex type and size gives the float positions (they are integers).
template <typename T>
void VertexArrayOf(GLenum type, int size) {
  static std::vector<T> data;
  data.assign(6 * size, T(0));
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < size && c < 3; ++c) data[i * size + c] = static_cast<T>(kPos[i][c]);
    if (size == 4) data[i * size + 3] = T(1);
  }
  glVertexPointer(size, type, 0, data.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
}

TEST_F(ApiArrays, EveryVertexType) {
  auto immediate = [] {
    glBegin(GL_TRIANGLE_FAN);
    for (const auto& p : kPos) glVertex2fv(p);
    glEnd();
  };
  for (int size : {2, 3, 4}) {
    ExpectSame(immediate, [size] { VertexArrayOf<GLshort>(GL_SHORT, size); });
    ExpectSame(immediate, [size] { VertexArrayOf<GLint>(GL_INT, size); });
    ExpectSame(immediate, [size] { VertexArrayOf<GLfloat>(GL_FLOAT, size); });
    ExpectSame(immediate, [size] { VertexArrayOf<GLdouble>(GL_DOUBLE, size); });
  }
}

// Colours and normals convert as glColor and glNormal do (§2.7, table 2.9).
template <typename T, int N>
void ColorTypeCase(GLenum type, void (*immediate_color)(const T*),
                   void (*immediate_normal)(const T*), ApiArrays* self,
                   void (ApiArrays::*expect)(const std::function<void()>&,
                                             const std::function<void()>&)) {
  static T col[6][N], nrm[6][3];
  for (int i = 0; i < 6; ++i) {
    for (int c = 0; c < N; ++c) {
      const double x = kCol[i][c] * 0.9;
      col[i][c] = std::is_floating_point_v<T> ? T(x) : T(x * double(std::numeric_limits<T>::max()));
    }
    for (int c = 0; c < 3; ++c) {
      const double x = kNrm[i][c];
      nrm[i][c] = std::is_floating_point_v<T> ? T(x)
                  : std::is_signed_v<T>       ? T(x * double(std::numeric_limits<T>::max()))
                                              : T(0);
    }
  }
  const bool normals = immediate_normal != nullptr;
  (self->*expect)(
      [=] {
        Light();
        glBegin(GL_TRIANGLE_FAN);
        for (int i = 0; i < 6; ++i) {
          immediate_color(col[i]);
          if (normals) immediate_normal(nrm[i]);
          glVertex3fv(kPos[i]);
        }
        glEnd();
      },
      [=] {
        Light();
        glVertexPointer(3, GL_FLOAT, 0, kPos);
        glColorPointer(N, type, 0, col);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        if (normals) {
          glNormalPointer(type, 0, nrm);
          glEnableClientState(GL_NORMAL_ARRAY);
        } else {
          glDisableClientState(GL_NORMAL_ARRAY);
        }
        glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
      });
}

TEST_F(ApiArrays, EveryColorAndNormalType) {
  auto e = &ApiArrays::ExpectSame;
#define UTAHGL_COLOR_CASE(T, TYPE, SUFFIX, NORMAL)                 \
  ColorTypeCase<T, 3>(TYPE, glColor3##SUFFIX##v, NORMAL, this, e); \
  ColorTypeCase<T, 4>(TYPE, glColor4##SUFFIX##v, NORMAL, this, e);
  UTAHGL_COLOR_CASE(GLbyte, GL_BYTE, b, glNormal3bv)
  UTAHGL_COLOR_CASE(GLubyte, GL_UNSIGNED_BYTE, ub, nullptr)
  UTAHGL_COLOR_CASE(GLshort, GL_SHORT, s, glNormal3sv)
  UTAHGL_COLOR_CASE(GLushort, GL_UNSIGNED_SHORT, us, nullptr)
  UTAHGL_COLOR_CASE(GLint, GL_INT, i, glNormal3iv)
  UTAHGL_COLOR_CASE(GLuint, GL_UNSIGNED_INT, ui, nullptr)
  UTAHGL_COLOR_CASE(GLfloat, GL_FLOAT, f, glNormal3fv)
  UTAHGL_COLOR_CASE(GLdouble, GL_DOUBLE, d, glNormal3dv)
#undef UTAHGL_COLOR_CASE
}

TEST_F(ApiArrays, EdgeFlagArray) {
  static const GLboolean flags[6] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE};
  ExpectSame([] { ImmediateFan(0, 6); },
             [] {
               FanArrays();
               glEdgeFlagPointer(0, flags);
               glEnableClientState(GL_EDGE_FLAG_ARRAY);
               glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
             });
  glEdgeFlag(GL_TRUE);
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  GLboolean edge = GL_TRUE;
  glGetBooleanv(GL_EDGE_FLAG, &edge);
  EXPECT_EQ(edge, GL_FALSE);
}

// Table 2.5: all fourteen interleaved formats, against the immediate commands.
struct Format {
  GLenum format;
  int t;   // texture coordinates
  int c;   // 0, 3 (C3F), 4 (C4F) or -4 (C4UB)
  bool n;  // N3F
  int v;   // vertex size
};
const Format kFormats[] = {
    {GL_V2F, 0, 0, false, 2},
    {GL_V3F, 0, 0, false, 3},
    {GL_C4UB_V2F, 0, -4, false, 2},
    {GL_C4UB_V3F, 0, -4, false, 3},
    {GL_C3F_V3F, 0, 3, false, 3},
    {GL_N3F_V3F, 0, 0, true, 3},
    {GL_C4F_N3F_V3F, 0, 4, true, 3},
    {GL_T2F_V3F, 2, 0, false, 3},
    {GL_T4F_V4F, 4, 0, false, 4},
    {GL_T2F_C4UB_V3F, 2, -4, false, 3},
    {GL_T2F_C3F_V3F, 2, 3, false, 3},
    {GL_T2F_N3F_V3F, 2, 0, true, 3},
    {GL_T2F_C4F_N3F_V3F, 2, 4, true, 3},
    {GL_T4F_C4F_N3F_V4F, 4, 4, true, 4},
};

// Packs the fan in format f (texture, colour, normal, vertex) with `extra` bytes per vertex.
std::vector<uint8_t> Pack(const Format& f, int extra, int* stride) {
  std::vector<uint8_t> out;
  auto put = [&](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    out.insert(out.end(), b, b + n);
  };
  for (int i = 0; i < 6; ++i) {
    const size_t start = out.size();
    const float t[4] = {float(i), 0.5f, 0.25f, 1.0f};
    put(t, f.t * sizeof(float));
    if (f.c > 0) put(kCol[i], f.c * sizeof(float));
    if (f.c < 0) {
      const GLubyte ub[4] = {GLubyte(kCol[i][0] * 255), GLubyte(kCol[i][1] * 255),
                             GLubyte(kCol[i][2] * 255), GLubyte(kCol[i][3] * 255)};
      put(ub, 4);
    }
    if (f.n) put(kNrm[i], 3 * sizeof(float));
    const float v[4] = {kPos[i][0], kPos[i][1], kPos[i][2], 1.0f};
    put(v, f.v * sizeof(float));
    out.insert(out.end(), extra, 0);
    *stride = static_cast<int>(out.size() - start);
  }
  return out;
}

TEST_F(ApiArrays, InterleavedArraysMatchImmediate) {
  for (const Format& f : kFormats) {
    for (int extra : {0, 8}) {
      SCOPED_TRACE(testing::Message() << "format 0x" << std::hex << f.format << " extra " << extra);
      int stride = 0;
      const std::vector<uint8_t> data = Pack(f, extra, &stride);
      ExpectSame(
          [&] {
            Light();
            glColor4f(0.8f, 0.6f, 0.4f, 1.0f);
            glBegin(GL_TRIANGLE_FAN);
            for (int i = 0; i < 6; ++i) {
              if (f.t) glTexCoord4f(float(i), 0.5f, f.t == 4 ? 0.25f : 0.0f, 1.0f);
              if (f.c > 0) glColor4f(kCol[i][0], kCol[i][1], kCol[i][2], f.c == 4 ? kCol[i][3] : 1);
              if (f.c < 0)
                glColor4ub(GLubyte(kCol[i][0] * 255), GLubyte(kCol[i][1] * 255),
                           GLubyte(kCol[i][2] * 255), GLubyte(kCol[i][3] * 255));
              if (f.n) glNormal3fv(kNrm[i]);
              glVertex3fv(kPos[i]);
            }
            glEnd();
          },
          [&] {
            Light();
            glColor4f(0.8f, 0.6f, 0.4f, 1.0f);
            glEnableClientState(GL_EDGE_FLAG_ARRAY);  // InterleavedArrays disables it
            glInterleavedArrays(f.format, extra ? stride : 0, data.data());
            glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
          });
      EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), f.t ? GL_TRUE : GL_FALSE);
      EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), f.c ? GL_TRUE : GL_FALSE);
      EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), f.n ? GL_TRUE : GL_FALSE);
      EXPECT_EQ(glIsEnabled(GL_EDGE_FLAG_ARRAY), GL_FALSE);
      EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_STRIDE), stride);
      glDisable(GL_LIGHTING);
    }
  }
}

}  // namespace
}  // namespace utahgl_test
