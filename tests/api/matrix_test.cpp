// §2.11.2: the matrix commands. Expected matrices are built here from the
// spec's formulas, in double precision, by a 4x4 type of the test's own.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "api/gl_test.h"

namespace utahgl_test {
namespace {

// Row-major: a[row][col], as the spec prints matrices.
struct M4 {
  double a[4][4] = {};

  static M4 Identity() {
    M4 m;
    for (int i = 0; i < 4; ++i) m.a[i][i] = 1;
    return m;
  }
  M4 operator*(const M4& o) const {
    M4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) r.a[i][j] += a[i][k] * o.a[k][j];
    return r;
  }
  M4 Transposed() const {
    M4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) r.a[i][j] = a[j][i];
    return r;
  }
  // GL order: column-major, element (row i, column j) at j * 4 + i.
  Mat16 ColumnMajor() const {
    Mat16 m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[j * 4 + i] = a[i][j];
    return m;
  }
};

M4 Rows(std::initializer_list<double> v) {
  M4 m;
  int i = 0;
  for (double x : v) {
    m.a[i / 4][i % 4] = x;
    ++i;
  }
  return m;
}

M4 Translate(double x, double y, double z) {
  return Rows({1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1});
}

M4 Scale(double x, double y, double z) {
  return Rows({x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1});
}

// §2.11.2: R = u u^T + cos(theta) (I - u u^T) + sin(theta) S, u the unit axis.
M4 Rotate(double degrees, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  const double u[3] = {x / len, y / len, z / len};
  const double t = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(t), s = std::sin(t);
  const double S[3][3] = {{0, -u[2], u[1]}, {u[2], 0, -u[0]}, {-u[1], u[0], 0}};
  M4 r = M4::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double uu = u[i] * u[j];
      r.a[i][j] = uu + c * ((i == j ? 1.0 : 0.0) - uu) + s * S[i][j];
    }
  return r;
}

// §2.11.2, the Frustum matrix.
M4 Frustum(double l, double r, double b, double t, double n, double f) {
  return Rows({2 * n / (r - l), 0, (r + l) / (r - l), 0,        //
               0, 2 * n / (t - b), (t + b) / (t - b), 0,        //
               0, 0, -(f + n) / (f - n), -2 * f * n / (f - n),  //
               0, 0, -1, 0});
}

// §2.11.2, the Ortho matrix.
M4 Ortho(double l, double r, double b, double t, double n, double f) {
  return Rows({2 / (r - l), 0, 0, -(r + l) / (r - l),   //
               0, 2 / (t - b), 0, -(t + b) / (t - b),   //
               0, 0, -2 / (f - n), -(f + n) / (f - n),  //
               0, 0, 0, 1});
}

// Matrices are stored in single precision: compare within a float tolerance.
::testing::AssertionResult MatrixNear(const Mat16& got, const M4& want) {
  const Mat16 w = want.ColumnMajor();
  double largest = 1.0;
  for (double x : w) largest = std::max(largest, std::abs(x));
  const double tol = 1e-5 * largest;  // a few float ulps of the largest element
  for (int i = 0; i < 16; ++i) {
    if (!(std::abs(got[i] - w[i]) <= tol)) {
      return ::testing::AssertionFailure() << "element (row " << i % 4 << ", col " << i / 4
                                           << ") is " << got[i] << ", expected " << w[i];
    }
  }
  return ::testing::AssertionSuccess();
}

class ApiMatrices : public GLTest {
 protected:
  // A start matrix that is not the identity, so that the order of the product
  // (current * new, §2.11.2) shows.
  void SetUp() override {
    GLTest::SetUp();
    start_ = Rows({1, 2, 0, 3, 0, 1, 4, -1, 5, 0, 2, 0, 0, 1, 0, 2});
    glLoadMatrixd(start_.ColumnMajor().data());
    ASSERT_GL_ERROR(GL_NO_ERROR);
  }
  Mat16 Modelview() const { return GetMatrix(GL_MODELVIEW_MATRIX); }
  M4 start_;
};

TEST_F(ApiMatrices, LoadMatrixfAndDAreColumnMajor) {
  EXPECT_TRUE(MatrixNear(Modelview(), start_));
  float f[16];
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(i + 1);
  glLoadMatrixf(f);
  // m[j*4+i] is row i, column j: the first four values are the first column.
  EXPECT_TRUE(
      MatrixNear(Modelview(), Rows({1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16})));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.11.2: LoadTransposeMatrix[fd](m) is LoadMatrix of the transpose.
TEST_F(ApiMatrices, LoadTransposeMatrix) {
  const M4 m = Rows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
  float f[16];
  double d[16];
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(d[i] = i + 1);  // row-major rows
  glLoadTransposeMatrixf(f);
  EXPECT_TRUE(MatrixNear(Modelview(), m));
  glLoadIdentity();
  glLoadTransposeMatrixd(d);
  EXPECT_TRUE(MatrixNear(Modelview(), m));
  EXPECT_TRUE(MatrixNear(GetMatrix(GL_TRANSPOSE_MODELVIEW_MATRIX), m.Transposed()));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, MultMatrixPostMultiplies) {
  const M4 m = Rows({2, 0, 1, 0, 0, 3, 0, 1, 1, 0, 1, 0, 0, 0, 0, 1});
  const Mat16 cm = m.ColumnMajor();
  float f[16];
  double d[16];
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(d[i] = cm[i]);
  glMultMatrixf(f);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * m));
  glMultMatrixd(d);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * m * m));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, MultTransposeMatrix) {
  const M4 m = Rows({2, 0, 1, 0, 0, 3, 0, 1, 1, 0, 1, 0, 0, 0, 0, 1});
  float f[16];
  double d[16];
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(d[i] = m.a[i / 4][i % 4]);
  glMultTransposeMatrixf(f);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * m));
  glMultTransposeMatrixd(d);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * m * m));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, Translate) {
  glTranslatef(1.5f, -2.0f, 3.25f);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Translate(1.5, -2, 3.25)));
  glTranslated(-0.5, 4.0, 0.0);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Translate(1.5, -2, 3.25) * Translate(-0.5, 4, 0)));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, Scale) {
  glScalef(2.0f, -0.5f, 3.0f);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Scale(2, -0.5, 3)));
  glScaled(0.25, 1.0, -1.0);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Scale(2, -0.5, 3) * Scale(0.25, 1, -1)));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, RotateAboutEachAxisAndAnArbitraryOne) {
  glLoadIdentity();
  glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
  // By hand: x -> y, y -> -x.
  EXPECT_TRUE(MatrixNear(Modelview(), Rows({0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})));
  glLoadIdentity();
  glRotated(90.0, 1.0, 0.0, 0.0);  // y -> z, z -> -y
  EXPECT_TRUE(MatrixNear(Modelview(), Rows({1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1})));
  glLoadIdentity();
  glRotatef(90.0f, 0.0f, 1.0f, 0.0f);  // z -> x, x -> -z
  EXPECT_TRUE(MatrixNear(Modelview(), Rows({0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1})));

  glLoadMatrixd(start_.ColumnMajor().data());
  glRotatef(37.0f, 1.0f, 2.0f, -2.0f);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Rotate(37, 1, 2, -2)));
  glRotated(-115.0, -3.0, 0.5, 1.0);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Rotate(37, 1, 2, -2) * Rotate(-115, -3, 0.5, 1)));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.11.2: the axis need not be of unit length; Rotate normalizes it.
TEST_F(ApiMatrices, RotateNormalizesTheAxis) {
  glLoadIdentity();
  glRotatef(30.0f, 0.0f, 0.0f, 5.0f);
  EXPECT_TRUE(MatrixNear(Modelview(), Rotate(30, 0, 0, 1)));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, Frustum) {
  glFrustum(-1.0, 2.0, -0.5, 1.5, 1.0, 100.0);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Frustum(-1, 2, -0.5, 1.5, 1, 100)));
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 2, 6);
  // By hand: 2n/(r-l) = 2, C = -(6+2)/4 = -2, D = -2*6*2/4 = -6.
  EXPECT_TRUE(MatrixNear(Modelview(), Rows({2, 0, 0, 0, 0, 2, 0, 0, 0, 0, -2, -6, 0, 0, -1, 0})));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(ApiMatrices, Ortho) {
  glOrtho(-2.0, 6.0, 0.0, 3.0, -1.0, 9.0);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Ortho(-2, 6, 0, 3, -1, 9)));
  glLoadIdentity();
  glOrtho(0, 32, 0, 32, -1, 1);
  // By hand: scale 2/32, translate -1; z: -2/2 = -1, tz = 0.
  EXPECT_TRUE(MatrixNear(Modelview(),
                         Rows({1.0 / 16, 0, 0, -1, 0, 1.0 / 16, 0, -1, 0, 0, -1, 0, 0, 0, 0, 1})));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.11.2: a sequence composes left to right: C * T * R * S.
TEST_F(ApiMatrices, SequenceComposes) {
  glTranslatef(1, 2, 3);
  glRotatef(45, 0, 1, 0);
  glScalef(2, 2, 2);
  glMultTransposeMatrixf(
      std::array<float, 16>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5f, 1}.data());
  const M4 want = start_ * Translate(1, 2, 3) * Rotate(45, 0, 1, 0) * Scale(2, 2, 2) *
                  Rows({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1});
  EXPECT_TRUE(MatrixNear(Modelview(), want));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.11.2: MatrixMode picks the stack the commands change; the others stay.
TEST_F(ApiMatrices, EachModeHasItsOwnMatrix) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -2, 2, -3, 3);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.25f, 0.0f);
  EXPECT_TRUE(MatrixNear(Modelview(), start_));
  EXPECT_TRUE(MatrixNear(GetMatrix(GL_PROJECTION_MATRIX), Ortho(-1, 1, -2, 2, -3, 3)));
  EXPECT_TRUE(MatrixNear(GetMatrix(GL_TEXTURE_MATRIX), Translate(0.5, 0.25, 0)));
  EXPECT_TRUE(MatrixNear(GetMatrix(GL_TRANSPOSE_PROJECTION_MATRIX),
                         Ortho(-1, 1, -2, 2, -3, 3).Transposed()));
  EXPECT_TRUE(
      MatrixNear(GetMatrix(GL_TRANSPOSE_TEXTURE_MATRIX), Translate(0.5, 0.25, 0).Transposed()));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §2.11.2: PushMatrix copies the top; PopMatrix restores the one below.
TEST_F(ApiMatrices, PushCopiesAndPopRestores) {
  glPushMatrix();
  EXPECT_EQ(GetInt(GL_MODELVIEW_STACK_DEPTH), 2);
  EXPECT_TRUE(MatrixNear(Modelview(), start_));
  glScalef(3, 3, 3);
  EXPECT_TRUE(MatrixNear(Modelview(), start_ * Scale(3, 3, 3)));
  glPopMatrix();
  EXPECT_EQ(GetInt(GL_MODELVIEW_STACK_DEPTH), 1);
  EXPECT_TRUE(MatrixNear(Modelview(), start_));
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  EXPECT_EQ(GetInt(GL_PROJECTION_STACK_DEPTH), 2);
  EXPECT_EQ(GetInt(GL_MODELVIEW_STACK_DEPTH), 1);
  glPopMatrix();
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// §6.1.2: GetFloatv returns the matrix as well as GetDoublev does.
TEST_F(ApiMatrices, GetFloatvReturnsTheMatrix) {
  glRotatef(33, 1, 1, 0);
  float f[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, f);
  Mat16 got;
  for (int i = 0; i < 16; ++i) got[i] = f[i];
  EXPECT_TRUE(MatrixNear(got, start_ * Rotate(33, 1, 1, 0)));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace
}  // namespace utahgl_test
