/* An ordinary OSMesa program: renders a lit, depth-tested scene and writes the
 * raw RGBA pixels to a file. Built once against Mesa's headers and libOSMesa,
 * once against utahgl; run through <build>/dropin both must agree. */
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 96, H = 96, SLICES = 20 };

static void sphere(float r) {
  for (int i = 0; i < SLICES; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= SLICES; ++j) {
      for (int k = 0; k < 2; ++k) {
        const double th = M_PI * (i + k) / SLICES, ph = 2 * M_PI * j / SLICES;
        const double x = sin(th) * cos(ph), y = cos(th), z = sin(th) * sin(ph);
        glNormal3d(x, y, z);
        glVertex3d(r * x, r * y, r * z);
      }
    }
    glEnd();
  }
}

int main(int argc, char **argv) {
  if (argc != 2) return 2;
  unsigned char *buf = calloc(W * H, 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
  printf("%s\n", (const char *)glGetString(GL_RENDERER));
  const GLfloat position[] = {1, 2, 2, 0}, specular[] = {1, 1, 1, 1};
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 2, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -4);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  sphere(1.1f);
  glFinish();
  FILE *f = fopen(argv[1], "wb");
  if (!f || fwrite(buf, 4, W * H, f) != W * H) return 1;
  fclose(f);
  OSMesaDestroyContext(ctx);
  free(buf);
  return 0;
}
