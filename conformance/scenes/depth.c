/* utahgl conformance suite: the depth buffer test (§4.1.6), glDepthMask (§4.2.2),
 * glClearDepth (§4.2.3) and glDepthRange (§2.10.1). */
#include "scene.h"
#include "shapes.h"

static void lights_on(void) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glPushMatrix();
  glLoadIdentity();
  sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
  glPopMatrix();
}

/* Half of a tilted plane, drawn with colours that vary along it. */
static void half_plane(int right) {
  float x0 = right ? 0.05f : -1.45f, x1 = right ? 1.45f : 0.05f;
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 6; ++i) {
    float y = -1.3f + 2.6f * (float)i / 6.0f;
    glColor3f(0.95f, 0.25f + 0.1f * (float)i, 0.2f);
    glVertex3f(x1, y, 0.0f);
    glColor3f(0.8f, 0.2f, 0.3f + 0.1f * (float)i);
    glVertex3f(x0, y, 0.0f);
  }
  glEnd();
}

/* --- depth_funcs -------------------------------------------------------------------------- */
static void draw_depth_funcs(void) {
  static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                  GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  for (int i = 0; i < 8; ++i) {
    sc_panel(i, 4, 2);
    sc_camera(3.6);
    /* 1. A lit sphere, GL_LESS. */
    glDepthFunc(GL_LESS);
    lights_on();
    glColor3f(0.3f, 0.8f, 0.4f);
    shape_sphere(0.8f, 32, 16, 0);
    glDisable(GL_LIGHTING);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
    /* 2. The left half of a plane through the sphere, in blue, GL_LESS. */
    glColor3f(0.25f, 0.35f, 0.95f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k <= 6; ++k) {
      float y = -1.3f + 2.6f * (float)k / 6.0f;
      glVertex3f(0.05f, y, 0.0f);
      glVertex3f(-1.45f, y, 0.0f);
    }
    glEnd();
    /* 3. The whole plane with the function under test: the left half has exactly the depths
     * stored by step 2 (same vertices), the right half is new. */
    glDepthFunc(funcs[i]);
    half_plane(0);
    half_plane(1);
  }
}

/* --- depth_mask --------------------------------------------------------------------------- */
static void draw_depth_mask(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  sc_camera(4.0);
  lights_on();
  /* Left: a plane in front drawn with the mask off, then a sphere behind it: the sphere is
   * drawn over the plane. Right: the same with the mask on: the sphere is hidden. */
  for (int i = 0; i < 2; ++i) {
    glPushMatrix();
    glTranslatef(i ? 0.9f : -0.9f, 0.0f, 0.0f);
    glDepthMask(i ? GL_TRUE : GL_FALSE);
    glColor3f(0.9f, 0.6f, 0.3f);
    shape_grid(-0.7f, -0.9f, 0.7f, 0.2f, 8, 8, 0);
    glDepthMask(GL_TRUE);
    glTranslatef(0.0f, 0.0f, -1.0f);
    glColor3f(0.4f, 0.6f, 0.95f);
    shape_sphere(0.75f, 32, 16, 0);
    glPopMatrix();
  }
  /* glClear(GL_DEPTH_BUFFER_BIT) with the mask off leaves the depth buffer alone: the last
   * sphere, far behind, stays hidden where the others are. */
  glDepthMask(GL_FALSE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthMask(GL_TRUE);
  glTranslatef(0.0f, 0.6f, -2.5f);
  glColor3f(0.9f, 0.9f, 0.9f);
  shape_sphere(0.8f, 32, 16, 0);
}

/* --- depth_clear -------------------------------------------------------------------------- */
static void draw_depth_clear(void) {
  glClearDepth(0.96);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  sc_camera(4.0);
  lights_on();
  /* Only the parts nearer than depth 0.96 (about z_eye = -4.6) are drawn. */
  glPushMatrix();
  glRotatef(-65.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.9f, 0.6f, 0.3f);
  shape_grid(-1.5f, -2.0f, 1.5f, 2.0f, 24, 24, 0);
  glPopMatrix();
  glTranslatef(-0.7f, 0.0f, -0.6f);
  glColor3f(0.4f, 0.6f, 0.95f);
  shape_sphere(0.75f, 32, 16, 0);
  /* Clearing the depth buffer alone (to 1) keeps the colours; the next sphere then lies
   * over everything that came before. */
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glTranslatef(1.4f, 0.3f, -2.0f);
  glColor3f(0.9f, 0.9f, 0.5f);
  shape_sphere(0.6f, 32, 16, 0);
}

/* --- depth_range -------------------------------------------------------------------------- */
static void two_objects(void) {
  glColor3f(0.4f, 0.6f, 0.95f);
  shape_sphere(0.8f, 32, 16, 0);
  glPushMatrix();
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.9f, 0.6f, 0.3f);
  shape_torus(0.75f, 0.25f, 32, 12, 0);
  glPopMatrix();
}
static void draw_depth_range(void) {
  glEnable(GL_DEPTH_TEST);
  /* Panel 1: a reversed range with GL_GREATER after a clear to depth 0 looks normal. */
  glClearDepth(0.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  sc_panel(1, 3, 1);
  sc_camera(3.4);
  lights_on();
  glDepthRange(1.0, 0.0);
  glDepthFunc(GL_GREATER);
  two_objects();
  /* The other panels start from depth 1 again (a depth-only clear keeps panel 1's colours). */
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_LESS);
  /* Panel 0: the sphere mapped to [0.5, 1], a plane behind it to [0, 0.5]: the plane wins. */
  sc_panel(0, 3, 1);
  glDepthRange(0.5, 1.0);
  glColor3f(0.4f, 0.6f, 0.95f);
  shape_sphere(0.8f, 32, 16, 0);
  glDepthRange(0.0, 0.5);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -1.0f);
  glColor3f(0.9f, 0.6f, 0.3f);
  shape_grid(-1.0f, -0.4f, 0.2f, 1.0f, 8, 8, 0);
  glPopMatrix();
  /* Panel 2: a narrow range [0.25, 0.3] still resolves the intersection. */
  sc_panel(2, 3, 1);
  glDepthRange(0.25, 0.3);
  two_objects();
  glDepthRange(0.0, 1.0);
}

/* --- depth_16bit / depth_24bit / depth_none ------------------------------------------------ */
static void draw_interpenetrating(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  sc_perspective(40.0, (double)scene_w / (double)scene_h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -4.0f);
  lights_on();
  glPushMatrix();
  glRotatef(-65.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.9f, 0.6f, 0.3f);
  shape_torus(0.9f, 0.3f, 48, 16, 0);
  glPopMatrix();
  glColor3f(0.4f, 0.6f, 0.95f);
  glTranslatef(0.35f, 0.0f, 0.0f);
  shape_sphere(0.7f, 40, 20, 0);
  glColor3f(0.5f, 0.9f, 0.5f);
  glTranslatef(-1.0f, -0.2f, 0.1f);
  shape_sphere(0.45f, 32, 16, 0);
}

#define DEPTH(nm, w, h, bits, fn, desc)                                              \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = bits, .draw = fn, .clear = SCENE_BG                                \
  }

const scene depth_scenes[] = {
    DEPTH("depth_funcs", 384, 192, 24, draw_depth_funcs,
          "Each glDepthFunc (NEVER, LESS, EQUAL, LEQUAL / GREATER, NOTEQUAL, GEQUAL, ALWAYS) "
          "drawing a plane over a sphere and over exactly equal depths (§4.1.6)."),
    DEPTH("depth_mask", 160, 128, 24, draw_depth_mask,
          "glDepthMask(FALSE) stops depth writes (left) but not the test; a depth clear under "
          "a false mask does nothing (§4.2.2, §4.2.3)."),
    DEPTH("depth_clear", 128, 128, 24, draw_depth_clear,
          "glClearDepth(0.96) hides everything farther; a depth-only clear keeps the colours "
          "(§4.2.3)."),
    DEPTH("depth_range", 288, 96, 24, draw_depth_range,
          "glDepthRange maps z to [n, f]: swapped ranges decide visibility, a reversed range "
          "with GL_GREATER, a narrow range (§2.10.1)."),
    DEPTH("depth_16bit", 128, 128, 16, draw_interpenetrating,
          "Interpenetrating objects with a 16-bit depth buffer (OSMesaCreateContextExt depth "
          "16) (§4.1.6)."),
    DEPTH("depth_24bit", 128, 128, 24, draw_interpenetrating,
          "Interpenetrating objects with a 24-bit depth buffer (§4.1.6)."),
    DEPTH("depth_none", 128, 128, 0, draw_interpenetrating,
          "GL_DEPTH_TEST enabled without a depth buffer: the test always passes, so later "
          "objects cover earlier ones (§4.1.6)."),
};
const int depth_scene_count = sizeof depth_scenes / sizeof depth_scenes[0];
