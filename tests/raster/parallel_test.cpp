// The raster threads: a large primitive is shared between threads, and a
// forked child, which has none of them, still draws it.
#include <GL/osmesa.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <vector>

namespace {

constexpr int kSize = 256;  // a full-buffer rect is large enough to be shared

// Draws a full-buffer red rect and tells whether every pixel became red.
bool draws_full_rect() {
  std::vector<uint8_t> buffer(kSize * kSize * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize)) return false;
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);
  glFinish();
  OSMesaDestroyContext(ctx);
  for (size_t i = 0; i < buffer.size(); i += 4)
    if (buffer[i] != 255 || buffer[i + 1] != 0) return false;
  return true;
}

TEST(RasterThreads, LargePrimitiveIsDrawnWhole) { EXPECT_TRUE(draws_full_rect()); }

TEST(RasterThreads, ForkedChildDrawsAlone) {
  ASSERT_TRUE(draws_full_rect());  // the workers exist now, in this process only
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(20);  // a child waiting for workers it does not have would hang
    _exit(draws_full_rect() ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
}

}  // namespace
