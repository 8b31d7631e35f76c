// Shared by the public-API tests: an OSMesa context current on a small RGBA
// buffer, error names for readable failures, and a snapshot of queryable state
// to show that a failed command changed nothing.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace utahgl_test {

inline std::string ErrorName(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "error 0x" + std::to_string(e);
  }
}

// Reads (and so clears) the error flag and compares it by name.
#define EXPECT_GL_ERROR(expected) \
  EXPECT_EQ(::utahgl_test::ErrorName(glGetError()), ::utahgl_test::ErrorName(expected))
#define ASSERT_GL_ERROR(expected) \
  ASSERT_EQ(::utahgl_test::ErrorName(glGetError()), ::utahgl_test::ErrorName(expected))

// Column-major 4x4 as glGet returns it.
using Mat16 = std::array<double, 16>;

inline std::vector<float> GetFloats(GLenum pname, int n) {
  std::vector<float> v(n, -12345.0f);
  glGetFloatv(pname, v.data());
  return v;
}

inline std::vector<GLint> GetInts(GLenum pname, int n) {
  std::vector<GLint> v(n, -12345);
  glGetIntegerv(pname, v.data());
  return v;
}

inline GLint GetInt(GLenum pname) { return GetInts(pname, 1)[0]; }

inline Mat16 GetMatrix(GLenum pname) {
  Mat16 m;
  m.fill(-12345.0);
  glGetDoublev(pname, m.data());
  return m;
}

// Every state value this snapshot knows, read as floats with glGetFloatv, with
// glGetLightfv / glGetMaterialfv for the light and material tables.
struct Snapshot {
  std::vector<float> values;
  std::vector<std::string> names;
  bool operator==(const Snapshot& o) const { return values == o.values; }
};

struct NamedQuery {
  GLenum pname;
  int count;
  const char* name;
};

#define UTAHGL_Q(p, n) \
  { p, n, #p }
inline const std::vector<NamedQuery>& SnapshotQueries() {
  static const std::vector<NamedQuery> q = {
      UTAHGL_Q(GL_CURRENT_COLOR, 4),
      UTAHGL_Q(GL_CURRENT_NORMAL, 3),
      UTAHGL_Q(GL_CURRENT_TEXTURE_COORDS, 4),
      UTAHGL_Q(GL_CURRENT_RASTER_POSITION, 4),
      UTAHGL_Q(GL_CURRENT_RASTER_POSITION_VALID, 1),
      UTAHGL_Q(GL_CURRENT_RASTER_COLOR, 4),
      UTAHGL_Q(GL_CURRENT_RASTER_DISTANCE, 1),
      UTAHGL_Q(GL_CURRENT_SECONDARY_COLOR, 4),
      UTAHGL_Q(GL_ARRAY_BUFFER_BINDING, 1),
      UTAHGL_Q(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1),
      UTAHGL_Q(GL_MATRIX_MODE, 1),
      UTAHGL_Q(GL_MODELVIEW_MATRIX, 16),
      UTAHGL_Q(GL_PROJECTION_MATRIX, 16),
      UTAHGL_Q(GL_TEXTURE_MATRIX, 16),
      UTAHGL_Q(GL_MODELVIEW_STACK_DEPTH, 1),
      UTAHGL_Q(GL_PROJECTION_STACK_DEPTH, 1),
      UTAHGL_Q(GL_TEXTURE_STACK_DEPTH, 1),
      UTAHGL_Q(GL_VIEWPORT, 4),
      UTAHGL_Q(GL_DEPTH_RANGE, 2),
      UTAHGL_Q(GL_SHADE_MODEL, 1),
      UTAHGL_Q(GL_COLOR_MATERIAL_FACE, 1),
      UTAHGL_Q(GL_COLOR_MATERIAL_PARAMETER, 1),
      UTAHGL_Q(GL_LIGHT_MODEL_AMBIENT, 4),
      UTAHGL_Q(GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
      UTAHGL_Q(GL_LIGHT_MODEL_TWO_SIDE, 1),
      UTAHGL_Q(GL_LIGHT_MODEL_COLOR_CONTROL, 1),
      UTAHGL_Q(GL_CULL_FACE_MODE, 1),
      UTAHGL_Q(GL_FRONT_FACE, 1),
      UTAHGL_Q(GL_DEPTH_FUNC, 1),
      UTAHGL_Q(GL_DEPTH_WRITEMASK, 1),
      UTAHGL_Q(GL_DEPTH_CLEAR_VALUE, 1),
      UTAHGL_Q(GL_COLOR_CLEAR_VALUE, 4),
      UTAHGL_Q(GL_COLOR_WRITEMASK, 4),
      UTAHGL_Q(GL_INDEX_CLEAR_VALUE, 1),
      UTAHGL_Q(GL_INDEX_WRITEMASK, 1),
      UTAHGL_Q(GL_SCISSOR_BOX, 4),
      UTAHGL_Q(GL_ALPHA_TEST_FUNC, 1),
      UTAHGL_Q(GL_ALPHA_TEST_REF, 1),
      UTAHGL_Q(GL_BLEND_SRC_RGB, 1),
      UTAHGL_Q(GL_BLEND_DST_RGB, 1),
      UTAHGL_Q(GL_BLEND_SRC_ALPHA, 1),
      UTAHGL_Q(GL_BLEND_DST_ALPHA, 1),
      UTAHGL_Q(GL_BLEND_EQUATION, 1),
      UTAHGL_Q(GL_BLEND_COLOR, 4),
      UTAHGL_Q(GL_LOGIC_OP_MODE, 1),
      UTAHGL_Q(GL_FOG_MODE, 1),
      UTAHGL_Q(GL_FOG_DENSITY, 1),
      UTAHGL_Q(GL_FOG_START, 1),
      UTAHGL_Q(GL_FOG_END, 1),
      UTAHGL_Q(GL_FOG_COLOR, 4),
      UTAHGL_Q(GL_FOG_COORDINATE_SOURCE, 1),
      UTAHGL_Q(GL_CURRENT_FOG_COORDINATE, 1),
      UTAHGL_Q(GL_PACK_ALIGNMENT, 1),
      UTAHGL_Q(GL_UNPACK_ALIGNMENT, 1),
      UTAHGL_Q(GL_PACK_ROW_LENGTH, 1),
      UTAHGL_Q(GL_UNPACK_ROW_LENGTH, 1),
      UTAHGL_Q(GL_PERSPECTIVE_CORRECTION_HINT, 1),
      UTAHGL_Q(GL_POINT_SMOOTH_HINT, 1),
      UTAHGL_Q(GL_LINE_SMOOTH_HINT, 1),
      UTAHGL_Q(GL_POLYGON_SMOOTH_HINT, 1),
      UTAHGL_Q(GL_FOG_HINT, 1),
      UTAHGL_Q(GL_LIGHTING, 1),
      UTAHGL_Q(GL_COLOR_MATERIAL, 1),
      UTAHGL_Q(GL_LIGHT0, 1),
      UTAHGL_Q(GL_LIGHT7, 1),
      UTAHGL_Q(GL_NORMALIZE, 1),
      UTAHGL_Q(GL_RESCALE_NORMAL, 1),
      UTAHGL_Q(GL_CULL_FACE, 1),
      UTAHGL_Q(GL_DEPTH_TEST, 1),
      UTAHGL_Q(GL_DITHER, 1),
      UTAHGL_Q(GL_SCISSOR_TEST, 1),
      UTAHGL_Q(GL_ALPHA_TEST, 1),
      UTAHGL_Q(GL_BLEND, 1),
      UTAHGL_Q(GL_COLOR_LOGIC_OP, 1),
      UTAHGL_Q(GL_FOG, 1),
      UTAHGL_Q(GL_COLOR_SUM, 1),
      UTAHGL_Q(GL_POINT_SIZE, 1),
      UTAHGL_Q(GL_POINT_SIZE_MIN, 1),
      UTAHGL_Q(GL_POINT_SIZE_MAX, 1),
      UTAHGL_Q(GL_POINT_FADE_THRESHOLD_SIZE, 1),
      UTAHGL_Q(GL_POINT_DISTANCE_ATTENUATION, 3),
      UTAHGL_Q(GL_LINE_WIDTH, 1),
      UTAHGL_Q(GL_LINE_STIPPLE_PATTERN, 1),
      UTAHGL_Q(GL_LINE_STIPPLE_REPEAT, 1),
      UTAHGL_Q(GL_LINE_STIPPLE, 1),
  };
  return q;
}
#undef UTAHGL_Q

inline Snapshot TakeSnapshot() {
  Snapshot s;
  auto add = [&](const std::string& name, const float* v, int n) {
    for (int i = 0; i < n; ++i) {
      s.values.push_back(v[i]);
      s.names.push_back(name + "[" + std::to_string(i) + "]");
    }
  };
  for (const NamedQuery& q : SnapshotQueries()) {
    const std::vector<float> v = GetFloats(q.pname, q.count);
    add(q.name, v.data(), q.count);
  }
  static const std::array<std::pair<GLenum, int>, 10> kLightParams = {{
      {GL_AMBIENT, 4},
      {GL_DIFFUSE, 4},
      {GL_SPECULAR, 4},
      {GL_POSITION, 4},
      {GL_SPOT_DIRECTION, 3},
      {GL_SPOT_EXPONENT, 1},
      {GL_SPOT_CUTOFF, 1},
      {GL_CONSTANT_ATTENUATION, 1},
      {GL_LINEAR_ATTENUATION, 1},
      {GL_QUADRATIC_ATTENUATION, 1},
  }};
  for (int l = 0; l < 8; ++l) {
    for (const auto& [pname, n] : kLightParams) {
      float v[4] = {-12345.0f, -12345.0f, -12345.0f, -12345.0f};
      glGetLightfv(GL_LIGHT0 + l, pname, v);
      add("light" + std::to_string(l) + "/" + std::to_string(pname), v, n);
    }
  }
  static const std::array<std::pair<GLenum, int>, 5> kMaterialParams = {{
      {GL_AMBIENT, 4},
      {GL_DIFFUSE, 4},
      {GL_SPECULAR, 4},
      {GL_EMISSION, 4},
      {GL_SHININESS, 1},
  }};
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    for (const auto& [pname, n] : kMaterialParams) {
      float v[4] = {-12345.0f, -12345.0f, -12345.0f, -12345.0f};
      glGetMaterialfv(face, pname, v);
      add("material" + std::to_string(face) + "/" + std::to_string(pname), v, n);
    }
  }
  return s;
}

// Names the first value that differs, for a readable failure.
inline ::testing::AssertionResult SameState(const Snapshot& before, const Snapshot& after) {
  if (before.values.size() != after.values.size())
    return ::testing::AssertionFailure() << "snapshots differ in size";
  for (size_t i = 0; i < before.values.size(); ++i) {
    const float a = before.values[i], b = after.values[i];
    if (!(a == b) && !(a != a && b != b))
      return ::testing::AssertionFailure()
             << before.names[i] << " changed from " << a << " to " << b;
  }
  return ::testing::AssertionSuccess();
}

// The buffers of a GLTest context: the colour image's size and the ancillary
// buffers' bits (OSMesaCreateContextExt's depth, stencil and accum arguments).
struct GLTestConfig {
  int width = 32;
  int height = 32;
  GLint depth_bits = 24;
  GLint stencil_bits = 0;
  GLint accum_bits = 0;
};

// A fresh RGBA context current on a width x height buffer (by default kWidth x
// kHeight with 24-bit depth), with guard bytes after it that no command may
// touch. A fixture needing other buffers passes its GLTestConfig to the
// constructor.
class GLTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = GLTestConfig{}.width;
  static constexpr int kHeight = GLTestConfig{}.height;
  static constexpr size_t kGuard = 256;
  static constexpr uint8_t kCanary = 0xA5;

  GLTest() = default;
  explicit GLTest(const GLTestConfig& config) : config_(config) {}

  void SetUp() override {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, config_.depth_bits, config_.stencil_bits,
                                  config_.accum_bits, nullptr);
    ASSERT_NE(ctx_, nullptr);
    buffer_.assign(ImageBytes() + kGuard, kCanary);
    ASSERT_EQ(
        OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, config_.width, config_.height),
        GL_TRUE);
    ASSERT_GL_ERROR(GL_NO_ERROR);
  }

  void TearDown() override {
    if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }

  // Pixel (x, y), y up from the bottom row (OSMESA_Y_UP is 1 by default).
  std::array<uint8_t, 4> Pixel(int x, int y) const {
    const uint8_t* p = &buffer_[(static_cast<size_t>(y) * config_.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }

  // The colour image's bytes, without the guard.
  std::vector<uint8_t> Image() const {
    return {buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(ImageBytes())};
  }

  bool GuardIntact() const {
    for (size_t i = ImageBytes(); i < buffer_.size(); ++i)
      if (buffer_[i] != kCanary) return false;
    return true;
  }

  size_t ImageBytes() const { return static_cast<size_t>(config_.width) * config_.height * 4; }

  const GLTestConfig config_;
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> buffer_;
};

}  // namespace utahgl_test
