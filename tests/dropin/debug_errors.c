/* UTAHGL_DEBUG_ERRORS=1: each recorded error is logged with the command the
 * program called, through libutahgl.so's exported entry points (a display
 * list's command under glCallList). Exits 0 when the log says so. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int main(void) {
  static unsigned char buffer[16 * 16 * 4];
  FILE* log = tmpfile();
  if (!log || setenv("UTAHGL_DEBUG_ERRORS", "1", 1) != 0) return 2;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) return 2;
  const int saved = dup(2);
  dup2(fileno(log), 2);
  glEnable(0x1234);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glLineWidth(-1.0f);
  glEndList();
  glCallList(list);
  glGetError();
  fflush(stderr);
  dup2(saved, 2);
  char text[4096];
  rewind(log);
  text[fread(text, 1, sizeof text - 1, log)] = '\0';
  fputs(text, stdout);
  const char* expected[] = {
      "utahgl: GL_INVALID_ENUM (0x0500) in glEnable\n",
      "utahgl: GL_INVALID_VALUE (0x0501) in glTexImage2D\n",
      "utahgl: GL_INVALID_VALUE (0x0501) in glCallList\n",
  };
  int failed = 0;
  for (int i = 0; i < 3; ++i) {
    if (!strstr(text, expected[i])) {
      printf("missing: %s", expected[i]);
      failed = 1;
    }
  }
  OSMesaDestroyContext(ctx);
  return failed;
}
