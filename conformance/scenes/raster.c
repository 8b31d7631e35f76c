/* utahgl conformance suite: polygon rasterization rules: culling and facing (§3.5.1), the
 * shared-edge rule (§3.5.1), and the colour mask (§4.2.2). */
#include "scene.h"
#include "shapes.h"

/* A bowl with an orange outside (front) and a blue inside (back), two-sided lighting, and
 * unlit points around it, which culling never affects. */
static void faces_panel(void) {
  sc_camera(3.6);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  sc_light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.6f, 1.0f, 0.0f);
  glEnable(GL_LIGHT1); /* from below, for the outside */
  sc_light4(GL_LIGHT1, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
  sc_light4(GL_LIGHT1, GL_POSITION, -0.3f, -1.0f, 0.7f, 0.0f);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.95f, 0.55f, 0.2f, 1.0f);
  sc_mat4(GL_BACK, GL_DIFFUSE, 0.3f, 0.5f, 0.95f, 1.0f);
  glPushMatrix();
  glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
  shape_bowl(1.0f, 32, 10, 0);
  glPopMatrix();
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 0.6f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 9; ++i) {
    glVertex2f(-1.05f + 0.26f * (float)i, -1.08f);
    glVertex2f(-1.05f + 0.26f * (float)i, 1.11f);
  }
  glEnd();
}

static void draw_cull_face(void) {
  static const GLenum modes[4] = {0, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  for (int i = 0; i < 4; ++i) {
    sc_panel(i, 4, 1);
    if (modes[i]) {
      glEnable(GL_CULL_FACE);
      glCullFace(modes[i]);
    } else {
      glDisable(GL_CULL_FACE);
    }
    faces_panel();
  }
}

static void draw_front_face(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  /* Left: no culling, GL_CW: the outside is now a back face (blue), the inside front (orange).
   * Middle: GL_CW with back faces culled. Right: GL_CCW with back faces culled. */
  sc_panel(0, 3, 1);
  glFrontFace(GL_CW);
  faces_panel();
  sc_panel(1, 3, 1);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  faces_panel();
  sc_panel(2, 3, 1);
  glFrontFace(GL_CCW);
  faces_panel();
}

static void draw_color_mask(void) {
  static const GLboolean masks[4][4] = {
      {GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE},
      {GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE},
      {GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE},
      {GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE},
  };
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  /* A clear with only green enabled, to the green the buffer already has: if the mask were
   * ignored, the background would turn purple. */
  glClearColor(0.6f, 0.2f, 0.8f, 0.0f);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.2f, 0.2f, 0.4f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_MATERIAL);
  for (int i = 0; i < 4; ++i) {
    sc_panel(i, 4, 1);
    sc_camera(3.4);
    /* An unlit grey-yellow square with alpha 0.6, then a lit sphere through the mask. */
    glDisable(GL_LIGHTING);
    glColor4f(0.8f, 0.8f, 0.4f, 0.6f);
    glRectf(-1.0f, -1.0f, 0.4f, 0.3f);
    glColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
    glColor4f(0.3f, 0.9f, 0.6f, 0.2f);
    glTranslatef(0.2f, 0.1f, 0.5f);
    shape_sphere(0.8f, 32, 16, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
}

/* Flat colours cycling over the triangles of a mesh. */
static void tri_colour(int k) {
  static const GLubyte c[7][3] = {{230, 50, 50},  {50, 200, 70},  {70, 90, 240},  {240, 210, 60},
                                  {210, 70, 210}, {60, 210, 210}, {250, 250, 250}};
  glColor3ubv(c[k % 7]);
}

static void draw_fill_rule(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  /* Lower left: a mesh with vertices on pixel centres, so that horizontal, vertical and
   * diagonal edges pass exactly through pixel centres. Each pixel belongs to one triangle. */
  int k = 0;
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 6; ++i) {
      float x0 = 4.5f + 9.0f * (float)i, y0 = 4.5f + 9.0f * (float)j, x1 = x0 + 9.0f,
            y1 = y0 + 9.0f;
      tri_colour(k++);
      glVertex2f(x0, y0);
      glVertex2f(x1, y0);
      glVertex2f(x1, y1);
      tri_colour(k++);
      glVertex2f(x0, y0);
      glVertex2f(x1, y1);
      glVertex2f(x0, y1);
    }
  }
  glEnd();
  /* Upper right: a fan around a pixel centre with vertices on integer coordinates. */
  static const int fan[9][2] = {{24, 0},   {24, 16},  {8, 24},   {0, 24}, {-16, 16},
                                {-24, -8}, {-8, -24}, {16, -24}, {24, 0}};
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 8; ++i) {
    tri_colour(i);
    glVertex2f(90.5f, 90.5f);
    glVertex2f(90.5f + (float)fan[i][0], 90.5f + (float)fan[i][1]);
    glVertex2f(90.5f + (float)fan[i + 1][0], 90.5f + (float)fan[i + 1][1]);
  }
  glEnd();
  /* Lower right and upper left: thin slivers sharing long edges at general positions. */
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 30; ++i) {
    tri_colour(i);
    glVertex2f(66.2f + 2.03f * (float)i, (i % 2) ? 4.3f : 58.7f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(3.3f, 123.6f);
  for (int i = 0; i < 16; ++i) {
    tri_colour(i + 3);
    glVertex2f(3.3f + 3.7f * (float)i, 62.1f + 0.9f * (float)i);
  }
  glEnd();
}

#define RAST(nm, w, h, fn, desc)                                                     \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene raster_scenes[] = {
    RAST("cull_face", 320, 80, draw_cull_face,
         "No culling, glCullFace BACK, FRONT and FRONT_AND_BACK on a two-sided bowl; points are "
         "never culled (§3.5.1)."),
    RAST("front_face", 240, 80, draw_front_face,
         "glFrontFace(GL_CW) swaps which side is front for two-sided lighting and culling, "
         "then GL_CCW again (§2.14.1, §3.5.1)."),
    RAST("color_mask", 320, 80, draw_color_mask,
         "glColorMask per channel (R; G+B; RGB without A; none) for drawing, and for glClear "
         "(§4.2.2)."),
    RAST("fill_rule", 128, 128, draw_fill_rule,
         "Edges through pixel centres (flat colours): each centre on a shared edge is drawn by "
         "exactly one triangle (§3.5.1); Mesa llvmpipe draws centres on left and bottom edges "
         "(window y up), softpipe on right and top."),
};
const int raster_scene_count = sizeof raster_scenes / sizeof raster_scenes[0];
