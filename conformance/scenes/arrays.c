/* utahgl conformance suite: client-side vertex arrays (§2.8). */
#include <math.h>

#include "scene.h"
#include "shapes.h"

/* --- arrays_draw_elements_interleaved ------------------------------------------------------ */
enum { SLICES = 32, STACKS = 16, SPHERE_VERTS = (SLICES + 1) * (STACKS + 1) };

static void draw_arrays_draw_elements_interleaved(void) {
  /* C4F_N3F_V3F: r g b a, nx ny nz, x y z per vertex (table 2.5). */
  static GLfloat v[SPHERE_VERTS][10];
  static GLushort idx[SLICES * STACKS * 6];
  int n = 0;
  for (int j = 0; j <= STACKS; ++j) {
    double phi = 3.14159265358979 * j / STACKS;
    for (int i = 0; i <= SLICES; ++i) {
      double th = 2.0 * 3.14159265358979 * i / SLICES;
      GLfloat *p = v[j * (SLICES + 1) + i];
      float nx = (float)(sin(phi) * cos(th)), ny = (float)cos(phi),
            nz = (float)(sin(phi) * sin(th));
      p[0] = 0.5f + 0.5f * nx;
      p[1] = 0.5f + 0.5f * ny;
      p[2] = 0.5f + 0.5f * nz;
      p[3] = 1.0f;
      p[4] = nx;
      p[5] = ny;
      p[6] = nz;
      p[7] = nx;
      p[8] = ny;
      p[9] = nz;
    }
  }
  for (int j = 0; j < STACKS; ++j) {
    for (int i = 0; i < SLICES; ++i) {
      GLushort a = (GLushort)(j * (SLICES + 1) + i), b = (GLushort)(a + SLICES + 1);
      /* Counter-clockwise seen from outside. */
      idx[n++] = a;
      idx[n++] = (GLushort)(a + 1);
      idx[n++] = b;
      idx[n++] = b;
      idx[n++] = (GLushort)(a + 1);
      idx[n++] = (GLushort)(b + 1);
    }
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, v);
  for (int k = 0; k < 2; ++k) {
    sc_panel(k, 2, 1);
    sc_camera(3.2);
    glRotatef(25.0f + 40.0f * (float)k, 1.0f, 0.3f, 0.0f);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, idx);
  }
}

/* --- arrays_draw_arrays_strided ------------------------------------------------------------ */
typedef struct strip_vertex {
  GLfloat pad;
  GLfloat pos[3];
  GLfloat more_pad[2];
} strip_vertex;

static void draw_arrays_draw_arrays_strided(void) {
  enum { N = 40 };
  static strip_vertex v[N];
  static GLubyte color[N][4];
  for (int i = 0; i < N; ++i) {
    double t = (double)(i / 2) / (N / 2 - 1);
    double a = 3.14159265358979 * (0.1 + 0.8 * t);
    double r = (i % 2) ? 1.0 : 0.55;
    v[i].pos[0] = (float)(r * cos(a) * 1.3);
    v[i].pos[1] = (float)(r * sin(a) * 1.3 - 0.6);
    v[i].pos[2] = (float)(0.3 * sin(4.0 * t));
    color[i][0] = (GLubyte)(40 + 200 * t);
    color[i][1] = (GLubyte)((i % 2) ? 220 : 60);
    color[i][2] = (GLubyte)(230 - 190 * t);
    color[i][3] = 255;
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  sc_camera(3.0);
  glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
  glVertexPointer(3, GL_FLOAT, sizeof(strip_vertex), v[0].pos);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, color);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, N);
  /* A second pass from the middle, shifted, with a disabled colour array (current colour). */
  glDisableClientState(GL_COLOR_ARRAY);
  glColor3f(0.9f, 0.8f, 0.2f);
  glTranslatef(0.0f, -0.9f, 0.0f);
  glDrawArrays(GL_TRIANGLE_STRIP, 10, 20);
}

#define ARRAYS(nm, w, h, fn, desc)                                                   \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene arrays_scenes[] = {
    ARRAYS("arrays_draw_elements_interleaved", 256, 128, draw_arrays_draw_elements_interleaved,
           "A lit sphere (colour material) from GL_C4F_N3F_V3F interleaved arrays drawn with "
           "glDrawElements and GL_UNSIGNED_SHORT indices (§2.8, table 2.5)."),
    ARRAYS("arrays_draw_arrays_strided", 192, 160, draw_arrays_draw_arrays_strided,
           "A triangle strip from a strided float vertex array and GL_UNSIGNED_BYTE colours, "
           "then part of it with the colour array disabled (current colour) (§2.8)."),
};
const int arrays_scene_count = sizeof arrays_scenes / sizeof arrays_scenes[0];
