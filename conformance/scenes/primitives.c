/* utahgl conformance suite: every primitive type under GL_FLAT with a different colour per
 * vertex, so the provoking vertex of §2.14.7 (table 2.12) decides each primitive's colour. */
#include <math.h>

#include "scene.h"
#include "shapes.h"

#define PI 3.14159265358979323846

/* Window-coordinate projection: one unit is one pixel, (0, 0) the lower left corner. */
static void pixel_space_flat(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
}

/* Twelve distinct colours, one per vertex index modulo 12, in several glColor variants. */
static void pal(int i) {
  static const GLubyte c[12][3] = {{240, 40, 40},  {40, 220, 60},   {60, 90, 250},  {250, 220, 40},
                                   {230, 60, 220}, {40, 220, 220},  {250, 140, 30}, {150, 60, 240},
                                   {140, 250, 90}, {250, 250, 250}, {120, 60, 20},  {20, 120, 90}};
  const GLubyte *p = c[((i % 12) + 12) % 12];
  switch (i % 4) {
    case 0: glColor3ubv(p); break;
    case 1: glColor4f(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, 1.0f); break;
    case 2: glColor3d(p[0] / 255.0, p[1] / 255.0, p[2] / 255.0); break;
    default: glColor4ub(p[0], p[1], p[2], 255); break;
  }
}

static void draw_prim_points(void) {
  pixel_space_flat();
  /* Integer variants, moved off the pixel corners by the modelview. */
  glPushMatrix();
  glTranslatef(0.3f, 0.6f, 0.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 20; ++i) {
    pal(i);
    switch (i % 4) {
      case 0: glVertex2i(4 + 6 * i, 124); break;
      case 1: glVertex2s((GLshort)(4 + 6 * i), 124); break;
      case 2: glVertex3i(4 + 6 * i, 124, 0); break;
      default: glVertex3s((GLshort)(4 + 6 * i), 124, 0); break;
    }
  }
  glEnd();
  glPopMatrix();
  glBegin(GL_POINTS);
  int k = 0;
  for (int j = 0; j < 20; ++j) {
    for (int i = 0; i < 20; ++i, ++k) {
      pal(k * 5 + j);
      float x = 4.3f + 6.0f * (float)i + 0.1f * (float)(j % 5);
      float y = 5.6f + 6.0f * (float)j;
      switch (k % 3) {
        case 0: glVertex2f(x, y); break;
        case 1: glVertex3f(x, y, 0.25f); break;
        default: glVertex4f(2.0f * x, 2.0f * y, 0.0f, 2.0f); break;
      }
    }
  }
  glEnd();
}

static void draw_prim_lines(void) {
  pixel_space_flat();
  glBegin(GL_LINES);
  /* A star of 24 segments (all slopes), not starting at the centre. */
  for (int i = 0; i < 24; ++i) {
    double a = 0.05 + 2.0 * PI * i / 24.0;
    pal(2 * i);
    glVertex2d(64.3 + 9.0 * cos(a), 64.2 + 9.0 * sin(a));
    pal(2 * i + 1);
    glVertex2d(64.3 + 58.0 * cos(a), 64.2 + 58.0 * sin(a));
  }
  /* Axis-aligned segments near the edges. */
  for (int i = 0; i < 4; ++i) {
    pal(3 * i);
    glVertex2f(3.3f, 3.4f + 2.0f * (float)i);
    pal(3 * i + 1);
    glVertex2f(60.7f, 3.4f + 2.0f * (float)i);
    pal(3 * i + 2);
    glVertex2f(122.4f - 2.0f * (float)i, 70.3f);
    pal(3 * i + 5);
    glVertex2f(122.4f - 2.0f * (float)i, 124.6f);
  }
  glEnd();
}

static void draw_prim_line_strip(void) {
  pixel_space_flat();
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 16; ++i) {
    pal(i);
    glVertex2f(6.3f + 7.6f * (float)i, i % 2 ? 50.7f : 8.2f);
  }
  glEnd();
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 40; ++i) {
    double a = 0.3 * i, r = 4.0 + 1.4 * i;
    pal(i + 3);
    glVertex2d(64.2 + r * cos(a), 90.1 + 0.55 * r * sin(a));
  }
  glEnd();
}

static void draw_prim_line_loop(void) {
  pixel_space_flat();
  /* A hexagon and a five-pointed star; each closing segment takes vertex 1's colour. */
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 6; ++i) {
    double a = 0.2 + 2.0 * PI * i / 6.0;
    pal(i);
    glVertex2d(36.3 + 28.0 * cos(a), 40.2 + 28.0 * sin(a));
  }
  glEnd();
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 5; ++i) {
    double a = 0.1 + 4.0 * PI * i / 5.0;
    pal(i + 6);
    glVertex2d(88.4 + 34.0 * sin(a), 80.3 + 34.0 * cos(a));
  }
  glEnd();
  glBegin(GL_LINE_LOOP);
  pal(9);
  glVertex2f(10.2f, 110.3f);
  pal(2);
  glVertex2f(50.6f, 121.7f);
  glEnd();
}

static void draw_prim_triangles(void) {
  pixel_space_flat();
  glBegin(GL_TRIANGLES);
  int k = 0;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i, ++k) {
      float x = 4.3f + 31.0f * (float)i, y = 3.7f + 31.0f * (float)j;
      pal(3 * k);
      glVertex2f(x, y);
      pal(3 * k + 1);
      glVertex2f(x + 27.0f - (float)j, y + 5.0f + (float)i);
      pal(3 * k + 2);
      glVertex2f(x + 4.0f + 3.0f * (float)i, y + 26.0f);
    }
  }
  glEnd();
}

static void draw_prim_triangle_strip(void) {
  pixel_space_flat();
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 14; ++i) {
    pal(i);
    glVertex2f(5.3f + 8.9f * (float)(i / 2) + (i % 2 ? 4.1f : 0.0f),
               i % 2 ? 18.6f + 2.0f * (float)i : 58.2f + 3.0f * (float)i);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 16; ++i) {
    double a = PI * i / 16.0, r = i % 2 ? 22.0 : 44.0;
    pal(i + 5);
    glVertex2d(64.2 + r * cos(a), 70.3 + r * sin(a));
  }
  glEnd();
}

static void draw_prim_triangle_fan(void) {
  pixel_space_flat();
  glBegin(GL_TRIANGLE_FAN);
  pal(9);
  glVertex2f(40.3f, 44.6f);
  for (int i = 0; i <= 11; ++i) {
    double a = 0.1 + 2.0 * PI * i / 11.0;
    pal(i);
    glVertex2d(40.3 + 36.0 * cos(a), 44.6 + 36.0 * sin(a));
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  pal(3);
  glVertex2f(90.1f, 80.2f);
  for (int i = 0; i < 6; ++i) {
    double a = 0.4 + 0.5 * i;
    pal(i + 4);
    glVertex2d(90.1 + 35.0 * cos(a), 80.2 + 40.0 * sin(a));
  }
  glEnd();
}

static void draw_prim_quads(void) {
  pixel_space_flat();
  glBegin(GL_QUADS);
  int k = 0;
  /* A 5x5 mesh of quads with shared edges, slightly sheared. */
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 5; ++i, ++k) {
      float x0 = 8.3f + 22.0f * (float)i + 1.3f * (float)j, y0 = 6.6f + 23.0f * (float)j;
      float x1 = x0 + 22.0f, y1 = y0 + 23.0f;
      pal(4 * k);
      glVertex2f(x0, y0);
      pal(4 * k + 1);
      glVertex2f(x1, y0);
      pal(4 * k + 2);
      glVertex2f(x1 + 1.3f, y1);
      pal(4 * k + 3);
      glVertex2f(x0 + 1.3f, y1);
    }
  }
  glEnd();
}

static void draw_prim_quad_strip(void) {
  pixel_space_flat();
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < 12; ++i) {
    double x = 6.3 + 10.5 * i, wob = 6.0 * sin(0.7 * i);
    pal(2 * i);
    glVertex2d(x, 20.4 + wob);
    pal(2 * i + 1);
    glVertex2d(x + 1.5, 58.8 + wob);
  }
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 10; ++i) {
    double a = PI * i / 10.0;
    pal(i + 7);
    glVertex2d(64.2 + 56.0 * cos(a), 68.3 + 54.0 * sin(a));
    pal(i + 1);
    glVertex2d(64.2 + 30.0 * cos(a), 68.3 + 28.0 * sin(a));
  }
  glEnd();
}

static void draw_prim_polygon(void) {
  pixel_space_flat();
  /* Convex polygons: the whole polygon takes vertex 1's colour. */
  glBegin(GL_POLYGON);
  for (int i = 0; i < 9; ++i) {
    double a = 0.15 + 2.0 * PI * i / 9.0;
    pal(i + 2);
    glVertex2d(40.4 + 33.0 * cos(a), 42.3 + 33.0 * sin(a));
  }
  glEnd();
  glBegin(GL_POLYGON);
  pal(5);
  glVertex2f(70.3f, 76.6f);
  pal(0);
  glVertex2f(122.7f, 84.2f);
  pal(1);
  glVertex2f(110.1f, 124.4f);
  pal(2);
  glVertex2f(78.5f, 118.3f);
  glEnd();
  glBegin(GL_POLYGON);
  pal(7);
  glVertex2f(84.3f, 8.6f);
  pal(3);
  glVertex2f(124.2f, 12.4f);
  pal(4);
  glVertex2f(100.7f, 60.1f);
  glEnd();
}

static void draw_prim_rect(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* glRect is a polygon of the current colour, counter-clockwise when x1 < x2 and y1 < y2. */
  pal(0);
  glRectf(4.3f, 5.6f, 40.2f, 30.7f);
  pal(1);
  glRecti(44, 6, 80, 30);
  pal(2);
  glRects(84, 6, 124, 31);
  pal(3);
  glRectd(4.7, 36.2, 60.3, 60.4);
  static const GLfloat f1[2] = {64.6f, 36.3f}, f2[2] = {123.2f, 60.8f};
  pal(4);
  glRectfv(f1, f2);
  static const GLint i1[2] = {5, 66}, i2[2] = {40, 90};
  pal(5);
  glRectiv(i1, i2);
  static const GLdouble d1[2] = {44.3, 65.6}, d2[2] = {84.2, 90.7};
  pal(6);
  glRectdv(d1, d2);
  static const GLshort s1[2] = {88, 66}, s2[2] = {124, 90};
  pal(7);
  glRectsv(s1, s2);
  /* With back faces culled, a rectangle with only x reversed (clockwise) disappears; one
   * with x and y reversed is counter-clockwise again and stays. */
  glEnable(GL_CULL_FACE);
  pal(8);
  glRectf(4.4f, 96.3f, 40.6f, 124.2f);
  pal(9);
  glRectf(82.3f, 96.1f, 44.2f, 124.6f);
  pal(11);
  glRectf(123.6f, 124.3f, 86.4f, 96.2f);
  glDisable(GL_CULL_FACE);
  /* Under a rotation glRect is an ordinary polygon. */
  glTranslatef(105.0f, 110.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  pal(10);
  glRectf(-6.2f, -4.3f, 6.1f, 4.4f);
}

#define PRIM(nm, fn, desc)                                                               \
  {                                                                                      \
    .name = nm, .description = desc, .width = 128, .height = 128, .format = OSMESA_RGBA, \
    .depth_bits = 0, .draw = fn, .clear = SCENE_BG                                       \
  }

const scene primitives_scenes[] = {
    PRIM("prim_points", draw_prim_points,
         "GL_POINTS of size 1 (glVertex2f, 3f, 4f, 2i, 2s, 3i, 3s): the pixel whose square holds "
         "the point "
         "(§3.3), its own vertex colour (§2.14.7)."),
    PRIM("prim_lines", draw_prim_lines,
         "GL_LINES in all directions, diamond-exit rule (§3.4.1); flat colour from vertex 2i "
         "(§2.14.7 table 2.12)."),
    PRIM("prim_line_strip", draw_prim_line_strip,
         "GL_LINE_STRIP: flat segment i takes vertex i+1's colour (§2.14.7 table 2.12), shared "
         "endpoints drawn once (§3.4.1)."),
    PRIM("prim_line_loop", draw_prim_line_loop,
         "GL_LINE_LOOP: segment i takes vertex i+1's colour and the closing segment vertex 1's "
         "(§2.14.7 table 2.12)."),
    PRIM("prim_triangles", draw_prim_triangles,
         "GL_TRIANGLES: flat triangle i takes vertex 3i's colour (§2.14.7 table 2.12)."),
    PRIM("prim_triangle_strip", draw_prim_triangle_strip,
         "GL_TRIANGLE_STRIP: flat triangle i takes vertex i+2's colour; shared edges drawn once "
         "(§2.14.7, §3.5.1)."),
    PRIM("prim_triangle_fan", draw_prim_triangle_fan,
         "GL_TRIANGLE_FAN: flat triangle i takes vertex i+2's colour (§2.14.7 table 2.12)."),
    PRIM("prim_quads", draw_prim_quads,
         "GL_QUADS mesh: flat quad i takes vertex 4i's colour; shared edges drawn once (§2.14.7 "
         "table 2.12, §3.5.1)."),
    PRIM("prim_quad_strip", draw_prim_quad_strip,
         "GL_QUAD_STRIP: flat quad i takes vertex 2i+2's colour (§2.14.7 table 2.12)."),
    PRIM("prim_polygon", draw_prim_polygon,
         "GL_POLYGON (convex): the whole polygon takes vertex 1's colour (§2.14.7 table 2.12)."),
    PRIM("prim_rect", draw_prim_rect,
         "glRect{s,i,f,d}[v] draw the polygon (x1,y1),(x2,y1),(x2,y2),(x1,y2): reversed corners "
         "wind clockwise and are culled (§2.9)."),
};
const int primitives_scene_count = sizeof primitives_scenes / sizeof primitives_scenes[0];
