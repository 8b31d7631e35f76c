/* utahgl conformance suite: coordinate transformations (§2.10) and the viewport (§2.10.1). */
#include <math.h>

#include "scene.h"
#include "shapes.h"

static void lit_begin(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  sc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
}

static void eye_light(void) {
  glPushMatrix();
  glLoadIdentity();
  sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
  glPopMatrix();
}

/* --- xform_frustum ------------------------------------------------------------------------ */
static void draw_xform_frustum(void) {
  lit_begin();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.32, 0.52, -0.3, 0.26, 1.0, 14.0); /* off-centre */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  eye_light();
  for (int i = 0; i < 5; ++i) {
    glPushMatrix();
    glTranslatef(-1.2f + 0.9f * (float)i, -0.3f + 0.2f * (float)i, -3.0f - 2.0f * (float)i);
    glColor3f(0.9f - 0.15f * (float)i, 0.3f + 0.12f * (float)i, 0.4f);
    shape_sphere(0.7f, 32, 16, 0);
    glPopMatrix();
  }
}

/* --- xform_ortho -------------------------------------------------------------------------- */
static void draw_xform_ortho(void) {
  lit_begin();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.3, 1.9, -1.35, 1.45, -4.0, 6.0); /* off-centre, near plane behind the eye */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  eye_light();
  glColor3f(0.4f, 0.7f, 0.9f);
  glPushMatrix();
  glTranslatef(-1.1f, 0.0f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  shape_torus(0.8f, 0.3f, 40, 16, 0);
  glPopMatrix();
  glColor3f(0.9f, 0.6f, 0.3f);
  glTranslatef(1.0f, 0.2f, 2.0f);
  shape_sphere(0.75f, 32, 16, 0);
}

/* --- xform_rotate_translate_scale --------------------------------------------------------- */
static void draw_xform_rotate_translate_scale(void) {
  lit_begin();
  glEnable(GL_NORMALIZE);
  sc_camera(4.6);
  eye_light();
  glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
  /* A three-joint arm: each segment an ellipsoid, scaled, rotated and translated. */
  glTranslated(-1.8, -1.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    glRotated(30.0 - 25.0 * i, 0.0, 0.0, 1.0);
    glRotatef(15.0f * (float)i, 1.0f, 0.0f, 0.0f);
    glPushMatrix();
    glTranslatef(0.7f, 0.0f, 0.0f);
    glScaled(0.7, 0.22, 0.22);
    glColor3f(0.8f, 0.35f + 0.2f * (float)i, 0.3f);
    shape_sphere(1.0f, 32, 16, 0);
    glPopMatrix();
    glTranslatef(1.4f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.5f, 0.9f);
    glPushMatrix();
    glScalef(0.25f, 0.25f, 0.25f);
    shape_sphere(1.0f, 24, 12, 0);
    glPopMatrix();
  }
  /* Rotation about an arbitrary, non-unit axis. */
  glRotatef(70.0f, 1.0f, 2.0f, 0.5f);
  glColor3f(0.9f, 0.9f, 0.4f);
  shape_torus(0.5f, 0.15f, 32, 12, 0);
}

/* --- xform_load_mult_matrix / xform_transpose_matrix ---------------------------------------- */
/* Column-major m (as glLoadMatrix) to row-major (as glLoadTransposeMatrix). */
static void transpose(const float *m, float *t) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) t[r * 4 + c] = m[c * 4 + r];
  }
}
static void transposed(const double *m, double *t) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) t[r * 4 + c] = m[c * 4 + r];
  }
}
static void draw_matrices(int use_transpose) {
  /* A perspective projection (as glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10)), column-major. */
  const float n = 1.0f, f = 10.0f;
  const float proj[16] = {
      2 * n, 0, 0, 0, 0, 2 * n, 0, 0, 0, 0, -(f + n) / (f - n), -1, 0, 0, -2 * f * n / (f - n), 0};
  /* A view: rotation by 30 degrees about y then translation (0.2, -0.1, -4). */
  const double c = cos(30.0 * 3.14159265358979 / 180.0), s = sin(30.0 * 3.14159265358979 / 180.0);
  const double view[16] = {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0.2, -0.1, -4.0, 1};
  /* A shear, and a rotation by 90 degrees about x with translation. */
  const float shear[16] = {1, 0, 0, 0, 0.4f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const double rotx[16] = {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0.9, 0.5, 0.0, 1};
  lit_begin();
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_PROJECTION);
  if (use_transpose) {
    float t[16];
    transpose(proj, t);
    glLoadTransposeMatrixf(t);
  } else {
    glLoadMatrixf(proj);
  }
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  eye_light();
  if (use_transpose) {
    double t[16];
    transposed(view, t);
    glLoadTransposeMatrixd(t);
  } else {
    glLoadMatrixd(view);
  }
  glPushMatrix();
  glTranslatef(-0.9f, 0.0f, 0.0f);
  if (use_transpose) {
    float t[16];
    transpose(shear, t);
    glMultTransposeMatrixf(t);
  } else {
    glMultMatrixf(shear);
  }
  glColor3f(0.9f, 0.5f, 0.3f);
  shape_sphere(0.7f, 32, 16, 0);
  glPopMatrix();
  if (use_transpose) {
    double t[16];
    transposed(rotx, t);
    glMultTransposeMatrixd(t);
  } else {
    glMultMatrixd(rotx);
  }
  glColor3f(0.4f, 0.8f, 0.5f);
  shape_torus(0.6f, 0.22f, 40, 16, 0);
}
static void draw_xform_load_mult_matrix(void) { draw_matrices(0); }
static void draw_xform_transpose_matrix(void) { draw_matrices(1); }

/* --- xform_push_pop ----------------------------------------------------------------------- */
static void tree(int depth) {
  glColor3f(0.3f + 0.12f * (float)depth, 0.8f - 0.1f * (float)depth, 0.4f);
  glPushMatrix();
  glScalef(0.28f, 0.28f, 0.28f);
  shape_sphere(1.0f, 16, 8, 0);
  glPopMatrix();
  if (depth == 5) return;
  for (int k = -1; k <= 1; k += 2) {
    glPushMatrix();
    glRotatef(38.0f * (float)k + 4.0f * (float)depth, 0.0f, 0.0f, 1.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.75f, 0.0f);
    glScalef(0.72f, 0.72f, 0.72f);
    tree(depth + 1);
    glPopMatrix();
  }
}
static void draw_xform_push_pop(void) {
  lit_begin();
  glEnable(GL_NORMALIZE);
  sc_camera(5.0);
  eye_light();
  glTranslatef(0.0f, -1.5f, 0.0f);
  tree(0); /* a binary tree 6 levels deep: nested glPushMatrix / glPopMatrix */
  /* A second projection pushed for an orthographic overlay, then popped. */
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 0.9f, 0.2f);
  glRectf(0.13f, 0.17f, 0.83f, 0.61f);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  /* Back under the perspective projection: must land just above the tree's root. */
  glColor3f(1.0f, 0.3f, 0.3f);
  glRectf(-0.3f, 0.35f, 0.3f, 0.5f);
}

/* --- xform_viewport ----------------------------------------------------------------------- */
static void draw_xform_viewport(void) {
  /* x, y, width, height; the last two lie partly outside the 128 x 128 buffer. */
  static const int vp[4][4] = {
      {3, 67, 58, 58}, {66, 70, 60, 40}, {-30, -20, 90, 80}, {80, 5, 80, 70}};
  lit_begin();
  for (int i = 0; i < 4; ++i) {
    glViewport(vp[i][0], vp[i][1], vp[i][2], vp[i][3]);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    eye_light();
    glColor3f(0.3f + 0.2f * (float)i, 0.8f - 0.15f * (float)i, 0.5f);
    shape_sphere(1.0f, 32, 16, 0);
  }
}

/* --- xform_homogeneous -------------------------------------------------------------------- */
static void draw_xform_homogeneous(void) {
  lit_begin();
  sc_camera(3.5);
  eye_light();
  glPushMatrix();
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glColor3f(0.7f, 0.6f, 0.9f);
  shape_sphere(0.8f, 32, 16, SHAPE_VERTEX4); /* every vertex (2x, 2y, 2z, 2) */
  glPopMatrix();
  glDisable(GL_LIGHTING);
  /* A quad whose corners have different w: colours interpolate with 1/w_clip weights. */
  glBegin(GL_TRIANGLE_STRIP);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex4f(0.2f * 0.5f, -0.9f * 0.5f, 0.0f, 0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex4f(1.2f * 3.0f, -0.9f * 3.0f, 0.0f, 3.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex4f(0.2f, 0.9f, 0.0f, 1.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex4d(1.2 * 1.5, 0.9 * 1.5, 0.0, 1.5);
  glEnd();
}

#define XF(nm, w, h, fn, desc)                                                       \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 24, .draw = fn, .clear = SCENE_BG                                  \
  }

const scene transform_scenes[] = {
    XF("xform_frustum", 192, 128, draw_xform_frustum,
       "An off-centre glFrustum projection of lit spheres at several depths (§2.10.2)."),
    XF("xform_ortho", 192, 128, draw_xform_ortho,
       "An off-centre glOrtho projection with a near plane behind the eye (§2.10.2)."),
    XF("xform_rotate_translate_scale", 192, 128, draw_xform_rotate_translate_scale,
       "glRotate (about a non-unit axis too), glTranslate and glScale, float and double, compose "
       "by post-multiplication (§2.10.2)."),
    XF("xform_load_mult_matrix", 128, 128, draw_xform_load_mult_matrix,
       "glLoadMatrix{f,d} and glMultMatrix{f,d} take column-major matrices (§2.10.2); the image "
       "equals xform_transpose_matrix's."),
    XF("xform_transpose_matrix", 128, 128, draw_xform_transpose_matrix,
       "glLoadTransposeMatrix{f,d} and glMultTransposeMatrix{f,d} take row-major matrices "
       "(§2.10.2)."),
    XF("xform_push_pop", 128, 128, draw_xform_push_pop,
       "Nested glPushMatrix/glPopMatrix on the modelview stack (a tree) and the projection "
       "stack (an overlay) (§2.10.2)."),
    XF("xform_viewport", 128, 128, draw_xform_viewport,
       "glViewport maps NDC to window coordinates, including viewports partly outside the "
       "buffer (§2.10.1)."),
    XF("xform_homogeneous", 128, 128, draw_xform_homogeneous,
       "glVertex4 with w != 1: the point is (x/w, y/w, z/w), attributes interpolate with "
       "clip-w weights (§2.10, §3.5.1)."),
};
const int transform_scene_count = sizeof transform_scenes / sizeof transform_scenes[0];
