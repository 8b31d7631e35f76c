/* Renders one cleared pixel through an installed utahgl and checks it. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  unsigned char px[4] = {0, 0, 0, 0};
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 1, 1)) return 1;
  glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  int ok = renderer && strstr(renderer, "utahgl") && px[0] == 255 && px[1] == 0 && px[2] == 255;
  printf("%s: %u %u %u %u\n", renderer ? renderer : "(null)", px[0], px[1], px[2], px[3]);
  OSMesaDestroyContext(ctx);
  return ok ? 0 : 1;
}
