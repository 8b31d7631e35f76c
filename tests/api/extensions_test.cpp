// GL_EXTENSIONS lists extensions that are GL 1.x features under other names:
// their commands are there, by name, and do what the core commands do.
#include <GL/osmesa.h>

#include <sstream>
#include <string>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

using ApiExtensions = GLTest;

std::string extensions() { return reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)); }

TEST_F(ApiExtensions, EveryListedCommandResolvesByName) {
  std::istringstream names(extensions());
  std::string name;
  int count = 0;
  while (names >> name) {
    EXPECT_EQ(name.rfind("GL_", 0), 0u) << name;
    ++count;
  }
  EXPECT_GE(count, 9);
  for (const char* f :
       {"glBindBufferARB", "glGenQueriesARB", "glWindowPos2iARB", "glSecondaryColor3fEXT",
        "glMultiDrawArraysEXT", "glDrawRangeElementsEXT", "glLoadTransposeMatrixfARB",
        "glVertexPointerEXT", "glEdgeFlagPointerEXT", "glDrawArraysEXT", "glGetPointervEXT"})
    EXPECT_NE(OSMesaGetProcAddress(f), nullptr) << f;
}

TEST_F(ApiExtensions, ArbBufferObjectsAreTheCoreOnes) {
  EXPECT_NE(extensions().find("GL_ARB_vertex_buffer_object"), std::string::npos);
  GLuint name = 0;
  glGenBuffersARB(1, &name);
  glBindBufferARB(GL_ARRAY_BUFFER_ARB, name);
  const float data[4] = {1, 2, 3, 4};
  glBufferDataARB(GL_ARRAY_BUFFER_ARB, sizeof data, data, GL_STATIC_DRAW_ARB);
  EXPECT_EQ(glIsBuffer(name), GL_TRUE);
  GLint size = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  EXPECT_EQ(size, static_cast<GLint>(sizeof data));
  glBindBufferARB(GL_ARRAY_BUFFER_ARB, 7);  // a name never generated still binds (§2.9)
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glBufferDataARB(GL_ARRAY_BUFFER_ARB, -1, nullptr, GL_STATIC_DRAW_ARB);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // the core command's errors too
}

TEST_F(ApiExtensions, ArbWindowPosSetsTheRasterPosition) {
  glWindowPos2iARB(5, 6);
  const std::vector<float> pos = GetFloats(GL_CURRENT_RASTER_POSITION, 4);
  EXPECT_FLOAT_EQ(pos[0], 5.0f);
  EXPECT_FLOAT_EQ(pos[1], 6.0f);
}

// EXT_vertex_array: the core arrays; the pointer commands' count is ignored.
TEST_F(ApiExtensions, ExtVertexArrayIsTheCoreArrays) {
  EXPECT_NE(extensions().find("GL_EXT_vertex_array"), std::string::npos);
  const float vertices[6] = {-1, -1, 1, -1, -1, 1};
  const float colors[9] = {0, 1, 0, 0, 1, 0, 0, 1, 0};
  const GLboolean flags[3] = {GL_TRUE, GL_TRUE, GL_TRUE};
  glVertexPointerEXT(2, GL_FLOAT, 0, 3, vertices);
  glColorPointerEXT(3, GL_FLOAT, 12, 1000, colors);  // any count
  glNormalPointerEXT(GL_FLOAT, 0, 0, colors);
  glTexCoordPointerEXT(1, GL_FLOAT, 4, 0, colors);
  glIndexPointerEXT(GL_FLOAT, 8, 0, colors);
  glEdgeFlagPointerEXT(0, 3, flags);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_SIZE_EXT), 2);
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_STRIDE_EXT), 12);
  EXPECT_EQ(GetInt(GL_TEXTURE_COORD_ARRAY_SIZE_EXT), 1);
  EXPECT_EQ(GetInt(GL_INDEX_ARRAY_STRIDE_EXT), 8);
  EXPECT_EQ(GetInt(GL_VERTEX_ARRAY_COUNT_EXT), 0);  // not kept (as Mesa answers)
  EXPECT_EQ(GetInt(GL_COLOR_ARRAY_COUNT_EXT), 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  void* p = nullptr;
  glGetPointervEXT(GL_VERTEX_ARRAY_POINTER_EXT, &p);
  EXPECT_EQ(p, vertices);
  glGetPointervEXT(GL_EDGE_FLAG_ARRAY_POINTER_EXT, &p);
  EXPECT_EQ(p, flags);
  glEnableClientState(GL_VERTEX_ARRAY_EXT);
  glEnableClientState(GL_COLOR_ARRAY_EXT);
  glDrawArraysEXT(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(Pixel(2, 2), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  glBegin(GL_POINTS);
  glArrayElementEXT(2);
  glEnd();
  EXPECT_EQ(GetFloats(GL_CURRENT_COLOR, 4)[1], 1.0f);
  // The core commands' errors.
  glVertexPointerEXT(2, GL_FLOAT, -1, 3, vertices);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glDrawArraysEXT(GL_TRIANGLES, 0, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glGetPointervEXT(GL_VERTEX_ARRAY_SIZE_EXT, &p);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

}  // namespace
}  // namespace utahgl_test
