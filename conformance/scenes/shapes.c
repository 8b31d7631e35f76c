/* utahgl conformance suite: tessellation and state helpers. */
#include "shapes.h"

#include <math.h>

#include "scene.h"

#define PI 3.14159265358979323846

static void emit(const float p[3], const float n[3], int flags) {
  if (flags & SHAPE_COLOR) {
    float c[3] = {0.5f + 0.45f * n[0], 0.5f + 0.45f * n[1], 0.55f + 0.4f * n[2]};
    if (flags & SHAPE_DOUBLE) {
      glColor3d(c[0], c[1], c[2]);
    } else {
      glColor3fv(c);
    }
  }
  if (!(flags & SHAPE_NO_NORMAL)) {
    if (flags & SHAPE_DOUBLE) {
      glNormal3d(n[0], n[1], n[2]);
    } else {
      glNormal3fv(n);
    }
  }
  if (flags & SHAPE_VERTEX4) {
    glVertex4f(2.0f * p[0], 2.0f * p[1], 2.0f * p[2], 2.0f);
  } else if (flags & SHAPE_DOUBLE) {
    glVertex3d(p[0], p[1], p[2]);
  } else {
    glVertex3fv(p);
  }
}

void shape_surface(surface_fn fn, int nu, int nv, int flags) {
  for (int i = 0; i < nv; ++i) {
    float v0 = (float)i / (float)nv, v1 = (float)(i + 1) / (float)nv;
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= nu; ++j) {
      float u = (float)j / (float)nu, p[3], n[3];
      fn(u, v1, p, n);
      emit(p, n, flags);
      fn(u, v0, p, n);
      emit(p, n, flags);
    }
    glEnd();
  }
}

static float g_r, g_r2, g_x0, g_y0, g_x1, g_y1, g_amp, g_freq;

static void sphere_point(float theta, float phi, float p[3], float n[3]) {
  n[0] = (float)(cos(phi) * sin(theta));
  n[1] = (float)sin(phi);
  n[2] = (float)(cos(phi) * cos(theta));
  p[0] = g_r * n[0];
  p[1] = g_r * n[1];
  p[2] = g_r * n[2];
}

static void sphere_fn(float u, float v, float p[3], float n[3]) {
  sphere_point((float)(2.0 * PI * u), (float)(PI * (v - 0.5)), p, n);
}

static void bowl_fn(float u, float v, float p[3], float n[3]) {
  sphere_point((float)(2.0 * PI * u), (float)(0.5 * PI * (v - 1.0)), p, n);
}

static void torus_fn(float u, float v, float p[3], float n[3]) {
  double a = 2.0 * PI * u, b = 2.0 * PI * v;
  n[0] = (float)(cos(b) * cos(a));
  n[1] = (float)(cos(b) * sin(a));
  n[2] = (float)sin(b);
  p[0] = (float)((g_r + g_r2 * cos(b)) * cos(a));
  p[1] = (float)((g_r + g_r2 * cos(b)) * sin(a));
  p[2] = (float)(g_r2 * sin(b));
}

static void grid_fn(float u, float v, float p[3], float n[3]) {
  p[0] = g_x0 + u * (g_x1 - g_x0);
  p[1] = g_y0 + v * (g_y1 - g_y0);
  p[2] = 0.0f;
  n[0] = 0.0f;
  n[1] = 0.0f;
  n[2] = 1.0f;
}

static void wave_fn(float u, float v, float p[3], float n[3]) {
  double x = 2.0 * u - 1.0, y = 2.0 * v - 1.0;
  double z = g_amp * sin(g_freq * x) * cos(g_freq * y);
  double dzdx = g_amp * g_freq * cos(g_freq * x) * cos(g_freq * y);
  double dzdy = -g_amp * g_freq * sin(g_freq * x) * sin(g_freq * y);
  double len = sqrt(dzdx * dzdx + dzdy * dzdy + 1.0);
  p[0] = (float)x;
  p[1] = (float)y;
  p[2] = (float)z;
  n[0] = (float)(-dzdx / len);
  n[1] = (float)(-dzdy / len);
  n[2] = (float)(1.0 / len);
}

void shape_sphere(float r, int slices, int stacks, int flags) {
  g_r = r;
  shape_surface(sphere_fn, slices, stacks, flags);
}

void shape_bowl(float r, int slices, int stacks, int flags) {
  g_r = r;
  shape_surface(bowl_fn, slices, stacks, flags);
}

void shape_torus(float major, float minor, int nmajor, int nminor, int flags) {
  g_r = major;
  g_r2 = minor;
  shape_surface(torus_fn, nmajor, nminor, flags);
}

void shape_grid(float x0, float y0, float x1, float y1, int nx, int ny, int flags) {
  g_x0 = x0;
  g_y0 = y0;
  g_x1 = x1;
  g_y1 = y1;
  shape_surface(grid_fn, nx, ny, flags);
}

void shape_wave(float amp, float freq, int n, int flags) {
  g_amp = amp;
  g_freq = freq;
  shape_surface(wave_fn, n, n, flags);
}

void sc_perspective(double fovy_deg, double aspect, double znear, double zfar) {
  double top = znear * tan(fovy_deg * PI / 360.0);
  glFrustum(-top * aspect, top * aspect, -top, top, znear, zfar);
}

void sc_look_at(double ex, double ey, double ez, double cx, double cy, double cz, double ux,
                double uy, double uz) {
  double f[3] = {cx - ex, cy - ey, cz - ez};
  double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (int i = 0; i < 3; ++i) f[i] /= fl;
  double s[3] = {f[1] * uz - f[2] * uy, f[2] * ux - f[0] * uz, f[0] * uy - f[1] * ux};
  double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (int i = 0; i < 3; ++i) s[i] /= sl;
  double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
  /* Column-major, as glMultMatrixd expects. */
  double m[16] = {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, 0, 0, 0, 1};
  glMultMatrixd(m);
  glTranslated(-ex, -ey, -ez);
}

/* Size of the viewport the last sc_panel() set (0: the whole buffer). */
static int g_vw, g_vh;

void sc_camera(double dist) {
  double aspect = g_vw > 0 ? (double)g_vw / (double)g_vh : (double)scene_w / (double)scene_h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  sc_perspective(40.0, aspect, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(0.0, 0.0, -dist);
}

void sc_panel(int i, int cols, int rows) {
  int pw = scene_w / cols, ph = scene_h / rows;
  int col = i % cols, row = i / cols;
  g_vw = pw;
  g_vh = ph;
  glViewport(col * pw, scene_h - (row + 1) * ph, pw, ph);
}

void sc_light4(GLenum light, GLenum pname, float a, float b, float c, float d) {
  GLfloat v[4] = {a, b, c, d};
  glLightfv(light, pname, v);
}

void sc_mat4(GLenum face, GLenum pname, float a, float b, float c, float d) {
  GLfloat v[4] = {a, b, c, d};
  glMaterialfv(face, pname, v);
}

void sc_material_default(float shininess) {
  sc_mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
  sc_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}
