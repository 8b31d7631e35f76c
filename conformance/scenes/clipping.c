/* utahgl conformance suite: primitive clipping against the view volume (§2.12). Clipped
 * vertices interpolate colour, so where the clipper puts them is visible. */
#include "scene.h"
#include "shapes.h"

static void projection(double znear, double zfar) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  sc_perspective(50.0, (double)scene_w / (double)scene_h, znear, zfar);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void lit_torus(void) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  sc_mat4(GL_BACK, GL_DIFFUSE, 0.9f, 0.3f, 0.3f, 1.0f);
  shape_torus(1.0f, 0.4f, 40, 16, 0);
  glDisable(GL_LIGHTING);
}

/* A floor from far away to behind the eye, with smoothly varying colours. */
static void colour_floor(float y, float z0, float z1) {
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 8; ++i) {
    float z = z0 + (z1 - z0) * (float)i / 8.0f;
    glColor3f(0.2f + 0.1f * (float)i, 0.9f - 0.1f * (float)i, 0.3f);
    glVertex3f(-2.3f, y, z);
    glColor3f(0.9f - 0.05f * (float)i, 0.3f, 0.2f + 0.1f * (float)i);
    glVertex3f(2.1f, y, z);
  }
  glEnd();
}

static void draw_clip_near(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  projection(2.0, 20.0);
  /* A floor that crosses the near plane (z = -2). */
  colour_floor(-0.9f, -12.0f, 0.5f);
  /* A torus whose front is cut away by the near plane: its inside shows. */
  glTranslatef(0.3f, 0.3f, -2.6f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  lit_torus();
}

static void draw_clip_far(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  projection(1.0, 5.25);
  colour_floor(-0.8f, -14.0f, -1.5f); /* crosses the far plane (z = -5.25) */
  /* A torus lying almost flat: its far part is beyond the far plane, cut open. */
  glTranslatef(-0.1f, 0.1f, -4.9f);
  glRotatef(-62.0f, 1.0f, 0.0f, 0.0f);
  lit_torus();
}

static void draw_clip_sides(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  /* Left panel: orthographic; triangles crossing each side, and one containing the view. */
  sc_panel(0, 2, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex2f(-1.7f, 0.31f);
  glColor3f(0.2f, 1.0f, 0.2f);
  glVertex2f(-0.33f, 0.52f);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex2f(-0.61f, 1.9f);
  glColor3f(1.0f, 1.0f, 0.2f);
  glVertex2f(0.21f, -2.3f);
  glColor3f(0.2f, 1.0f, 1.0f);
  glVertex2f(3.1f, -0.12f);
  glColor3f(1.0f, 0.2f, 1.0f);
  glVertex2f(0.37f, -0.08f);
  glEnd();
  /* Right panel: perspective; a huge triangle around the whole view, and one crossing the
   * left, top and right planes. */
  sc_panel(1, 2, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  sc_perspective(50.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.9f, 0.9f);
  glVertex3f(-40.3f, -30.7f, -8.0f);
  glColor3f(0.1f, 0.1f, 0.6f);
  glVertex3f(40.1f, -31.2f, -8.0f);
  glColor3f(0.6f, 0.1f, 0.1f);
  glVertex3f(0.3f, 50.2f, -8.0f);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex3f(-6.1f, 0.9f, -3.0f);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex3f(5.7f, 1.3f, -3.0f);
  glColor3f(0.0f, 1.0f, 0.3f);
  glVertex3f(0.2f, -0.7f, -3.0f);
  glEnd();
}

static void draw_clip_behind_eye(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  projection(0.5, 20.0);
  glBegin(GL_TRIANGLES);
  /* One vertex behind the eye (z_eye > 0, so w_clip < 0). */
  glColor3f(1.0f, 0.1f, 0.1f);
  glVertex3f(-1.6f, -0.8f, -3.0f);
  glColor3f(0.1f, 1.0f, 0.1f);
  glVertex3f(-0.2f, -1.1f, -4.0f);
  glColor3f(0.1f, 0.1f, 1.0f);
  glVertex3f(-0.6f, -0.4f, 2.0f);
  /* Two vertices behind the eye. */
  glColor3f(1.0f, 1.0f, 0.2f);
  glVertex3f(0.7f, 0.5f, -3.5f);
  glColor3f(0.2f, 1.0f, 1.0f);
  glVertex3f(1.4f, 0.2f, 3.0f);
  glColor3f(1.0f, 0.2f, 1.0f);
  glVertex3f(0.3f, 1.6f, 1.5f);
  glEnd();
  /* A strip passing beside the eye and behind it. */
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 6; ++i) {
    float z = -6.0f + 2.0f * (float)i;
    glColor3f(0.3f, 0.2f + 0.12f * (float)i, 0.9f - 0.1f * (float)i);
    glVertex3f(0.45f, -0.9f, z);
    glColor3f(0.9f, 0.8f - 0.1f * (float)i, 0.2f);
    glVertex3f(1.7f, -0.5f, z);
  }
  glEnd();
}

#define CLIP(nm, w, h, fn, desc)                                                     \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene clipping_scenes[] = {
    CLIP("clip_near", 160, 128, draw_clip_near,
         "A floor and a torus crossing the near plane are clipped there, clipped vertices "
         "interpolating colour (§2.12)."),
    CLIP("clip_far", 160, 128, draw_clip_far,
         "A floor and a torus crossing the far plane are clipped there (§2.12)."),
    CLIP("clip_sides", 256, 128, draw_clip_sides,
         "Triangles crossing the left, right, top and bottom planes, and one enclosing the view, "
         "orthographic and perspective (§2.12)."),
    CLIP("clip_behind_eye", 160, 128, draw_clip_behind_eye,
         "Triangles with one or two vertices behind the eye (w_clip < 0) are clipped in clip "
         "space, never projected through the eye (§2.12)."),
};
const int clipping_scene_count = sizeof clipping_scenes / sizeof clipping_scenes[0];
