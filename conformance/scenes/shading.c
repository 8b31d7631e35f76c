/* utahgl conformance suite: shading (§2.14.7) and normal transformation (§2.10.3). */
#include <math.h>

#include "scene.h"
#include "shapes.h"

/* --- shade_smooth ------------------------------------------------------------------------- */
static void draw_shade_smooth(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  /* Left: an orthographic fan of 12 triangles, colours given as ubyte, float and double. */
  sc_panel(0, 2, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.1, 1.1, -1.1, 1.1, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLE_FAN);
  glColor3ub(255, 255, 255);
  glVertex2f(0.013f, -0.021f);
  for (int i = 0; i <= 12; ++i) {
    double a = 0.07 + i * 3.14159265358979 / 6.0;
    switch (i % 3) {
      case 0: glColor4ub(230, 20, 40, 255); break;
      case 1: glColor3f(0.1f, 0.85f, 0.2f); break;
      default: glColor3d(0.15, 0.25, 0.95); break;
    }
    glVertex2d(cos(a) * (i % 2 ? 1.0 : 0.8), sin(a) * (i % 2 ? 1.0 : 0.8));
  }
  glEnd();
  /* Right: a quad tilted away in perspective; colours interpolate perspective-correctly. */
  sc_panel(1, 2, 1);
  sc_camera(3.0);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(-1.03f, -1.52f, 0.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(1.01f, -1.52f, 0.0f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex3f(1.01f, 1.47f, 0.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(-1.03f, -1.52f, 0.0f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex3f(1.01f, 1.47f, 0.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-1.03f, 1.47f, 0.0f);
  glEnd();
  /* Stripes across the quad make the perspective visible. */
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 6; ++i) {
    float y = -1.3f + 0.5f * (float)i;
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(-0.2f, y, 0.01f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex3f(0.2f, y, 0.01f);
    glVertex3f(0.2f, y + 0.1f, 0.01f);
  }
  glEnd();
}

/* --- shade_flat_lit ----------------------------------------------------------------------- */
static void draw_shade_flat_lit(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
  sc_material_default(20.0f);
  sc_panel(0, 2, 1);
  sc_camera(3.2);
  shape_sphere(1.0f, 24, 12, 0);
  sc_panel(1, 2, 1);
  sc_camera(4.0);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  shape_torus(1.0f, 0.45f, 32, 12, 0);
}

/* --- normalize_nonuniform / rescale_uniform ------------------------------------------------ */
static void normal_panels(float sx, float sy, float sz, float normal_len) {
  static const GLenum modes[3] = {0, GL_RESCALE_NORMAL, GL_NORMALIZE};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
  sc_material_default(16.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.5f, 0.5f, 0.45f, 1.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
  for (int i = 0; i < 3; ++i) {
    sc_panel(i, 3, 1);
    if (modes[i]) glEnable(modes[i]);
    sc_camera(3.4);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glScalef(sx, sy, sz);
    /* Normals of length normal_len (1 = unit), as glNormal3f with the sphere's directions. */
    for (int s = 0; s < 16; ++s) {
      double p0 = 3.14159265358979 * ((double)s / 16.0 - 0.5);
      double p1 = 3.14159265358979 * ((double)(s + 1) / 16.0 - 0.5);
      glBegin(GL_TRIANGLE_STRIP);
      for (int j = 0; j <= 36; ++j) {
        double t = 2.0 * 3.14159265358979 * j / 36.0;
        double ps[2] = {p1, p0};
        for (int k = 0; k < 2; ++k) {
          float n[3] = {(float)(cos(ps[k]) * sin(t)), (float)sin(ps[k]),
                        (float)(cos(ps[k]) * cos(t))};
          glNormal3f(n[0] * normal_len, n[1] * normal_len, n[2] * normal_len);
          glVertex3f(n[0], n[1], n[2]);
        }
      }
      glEnd();
    }
    if (modes[i]) glDisable(modes[i]);
  }
}
static void draw_normalize_nonuniform(void) { normal_panels(1.25f, 0.55f, 0.8f, 1.0f); }
static void draw_rescale_uniform(void) { normal_panels(0.7f, 0.7f, 0.7f, 1.0f); }
static void draw_normalize_nonunit(void) { normal_panels(1.0f, 1.0f, 1.0f, 0.6f); }

#define SHADE(nm, w, h, fn, desc)                                                    \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene shading_scenes[] = {
    SHADE("shade_smooth", 256, 128, draw_shade_smooth,
          "GL_SMOOTH: unlit vertex colours (ubyte, float, double) interpolated across a fan, and "
          "perspective-correctly across a tilted quad (§2.14.7, §3.5.1)."),
    SHADE("shade_flat_lit", 256, 128, draw_shade_flat_lit,
          "GL_FLAT on lit strips: each triangle takes the colour lit at its provoking (last) "
          "vertex (§2.14.7)."),
    SHADE("normalize_nonuniform", 288, 96, draw_normalize_nonuniform,
          "Non-uniform scale: neither, GL_RESCALE_NORMAL (wrong but per its formula) and "
          "GL_NORMALIZE (right) transform normals per §2.10.3."),
    SHADE("rescale_uniform", 288, 96, draw_rescale_uniform,
          "Uniform scale 0.7: unnormalised normals (too bright), GL_RESCALE_NORMAL and "
          "GL_NORMALIZE (both unit) per §2.10.3."),
    SHADE("normalize_nonunit", 288, 96, draw_normalize_nonunit,
          "Normals of length 0.6 under identity scale: neither and GL_RESCALE_NORMAL keep the "
          "length (dim), GL_NORMALIZE restores it (§2.10.3)."),
};
const int shading_scene_count = sizeof shading_scenes / sizeof shading_scenes[0];
