/* utahgl conformance suite: client clip planes (§2.12), given in object coordinates and kept in
 * eye coordinates, clipping triangles, lines, points and the raster position (§2.13). */
#include "scene.h"
#include "shapes.h"

static void projection(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  sc_perspective(45.0, (double)scene_w / (double)scene_h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void plane(GLenum p, double a, double b, double c, double d) {
  const GLdouble eq[4] = {a, b, c, d};
  glClipPlane(p, eq);
  glEnable(p);
}

static void two_sided_light(void) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.5f, 1.0f, 0.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.7f, 0.9f, 1.0f);
  sc_mat4(GL_BACK, GL_DIFFUSE, 0.9f, 0.4f, 0.2f, 1.0f);
}

static void draw_sphere_one_plane(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  projection();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  /* Cuts the sphere open along a slanted plane: its inside (back faces) shows. */
  plane(GL_CLIP_PLANE0, 0.4, -1.0, 0.3, 0.2);
  two_sided_light();
  shape_sphere(1.4f, 32, 16, 0);
}

static void draw_torus_two_planes(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  projection();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  plane(GL_CLIP_PLANE2, 1.0, 0.2, 0.0, 0.3);
  plane(GL_CLIP_PLANE5, -0.3, 1.0, 0.5, 0.4);
  two_sided_light();
  glShadeModel(GL_SMOOTH);
  shape_torus(1.1f, 0.45f, 40, 16, 0);
}

static void draw_lines_points(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* x + y <= 150 and y >= 20 (in pixels). */
  plane(GL_CLIP_PLANE1, -1.0, -1.0, 0.0, 150.0);
  plane(GL_CLIP_PLANE3, 0.0, 1.0, 0.0, -20.0);
  glBegin(GL_LINES);
  for (int i = 0; i < 12; ++i) {
    glColor3f(1.0f, 0.1f * (float)i, 0.2f);
    glVertex2f(4.5f + 10.0f * (float)i, 3.5f);
    glColor3f(0.2f, 0.9f, 1.0f - 0.08f * (float)i);
    glVertex2f(40.5f + 8.0f * (float)i, 124.5f);
  }
  glEnd();
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 16; ++i) {
    glColor3f(0.9f, 0.9f, 0.06f * (float)i);
    glVertex2f(10.5f + 9.0f * (float)i, 60.5f + (float)((i * 37) % 50));
  }
  glEnd();
  glBegin(GL_POINTS);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 20; ++i) {
      glColor3f(0.05f * (float)i, 1.0f, 0.06f * (float)j);
      glVertex2f(2.5f + 8.0f * (float)i, 1.5f + 8.0f * (float)j);
    }
  glEnd();
}

/* Planes given under one model-view matrix clip geometry drawn under another: they stay put
 * in eye space (§2.12). */
static void draw_plane_under_modelview(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  projection();
  glPushMatrix();
  glTranslatef(0.5f, 0.0f, -5.0f);
  glRotatef(60.0f, 0.0f, 0.0f, 1.0f);
  glScalef(2.0f, 0.5f, 1.0f);
  plane(GL_CLIP_PLANE4, 1.0, 0.0, 0.0, 0.1); /* x >= -0.1 in these object coordinates */
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-0.3f, 0.2f, -5.5f);
  glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
  two_sided_light();
  shape_torus(1.0f, 0.5f, 36, 14, 0);
  glPopMatrix();
  glDisable(GL_LIGHTING);
  /* An unlit smooth quad behind, clipped by the same plane. Its colours are
   * affine (v0 + v2 = v1 + v3), so either diagonal interpolates them alike:
   * Mesa's draw pipeline re-splits a clipped quad, utahgl keeps its split. */
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex3f(-3.0f, -2.0f, -8.0f);
  glColor3f(1.0f, 0.2f, 0.6f);
  glVertex3f(3.0f, -2.0f, -8.0f);
  glColor3f(1.0f, 1.0f, 0.2f);
  glVertex3f(3.0f, 2.0f, -8.0f);
  glColor3f(0.2f, 1.0f, 0.6f);
  glVertex3f(-3.0f, 2.0f, -8.0f);
  glEnd();
}

/* §2.13: a raster position outside a client plane is invalid, so bitmaps there draw nothing. */
static void draw_raster_position(void) {
  static const GLubyte glyph[8] = {0x18, 0x3c, 0x7e, 0xff, 0xff, 0x7e, 0x3c, 0x18};
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  plane(GL_CLIP_PLANE0, 1.0, -0.5, 0.0, -30.0); /* x - y / 2 >= 30 */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 10; ++i) {
      glColor3f(0.1f * (float)i, 0.5f + 0.06f * (float)j, 1.0f - 0.1f * (float)j);
      glRasterPos2i(4 + 12 * i, 4 + 12 * j);
      glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, glyph);
    }
}

#define CLIPPLANE(nm, w, h, fn, desc)                                                \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene clip_planes_scenes[] = {
    CLIPPLANE("clip_plane_sphere", 160, 128, draw_sphere_one_plane,
              "A lit sphere cut open by one client clip plane shows its two-sided lit inside "
              "(§2.12)."),
    CLIPPLANE("clip_plane_torus_two", 160, 128, draw_torus_two_planes,
              "Two client clip planes together cut a lit torus (§2.12)."),
    CLIPPLANE("clip_plane_lines_points", 160, 128, draw_lines_points,
              "Lines, a line strip and points against two client planes; clipped line ends "
              "interpolate colour (§2.12)."),
    CLIPPLANE("clip_plane_modelview", 160, 128, draw_plane_under_modelview,
              "A plane given under a scaled, rotated model-view matrix is kept in eye space and "
              "clips geometry drawn under another one (§2.12)."),
    CLIPPLANE("clip_plane_raster_pos", 128, 104, draw_raster_position,
              "Raster positions outside a client plane are invalid, so their bitmaps are not "
              "drawn (§2.12, §2.13)."),
};
const int clip_planes_scene_count = sizeof clip_planes_scenes / sizeof clip_planes_scenes[0];
