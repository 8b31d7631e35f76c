/* utahgl conformance suite: selection (§5.2) and feedback (§5.3). Each scene selects or feeds
 * back in draw(), returns to RENDER mode and draws what the buffer holds, so the compared image
 * shows the buffer: one row of cells per hit record (name count, minimum and maximum depth as
 * grey levels of their top byte, then one colour per name) or per feedback token (its type as a
 * colour, then the vertex: x, y, z, w as grey levels, colour and texture coordinates as
 * colours). The first row shows glRenderMode's result (red: -1). */
#include <math.h>

#include "scene.h"
#include "shapes.h"

#define PITCH 4 /* cells of 3 x 3 pixels, 4 apart */

static int g_row, g_col;

static void start_rows(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glViewport(0, 0, scene_w, scene_h);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glClear(GL_COLOR_BUFFER_BIT);
  g_row = 0;
  g_col = 0;
}

static unsigned char level(double v) {
  return (unsigned char)(v <= 0.0 ? 0 : v >= 255.0 ? 255 : lrint(v));
}

static void cell(unsigned char r, unsigned char g, unsigned char b) {
  if (g_col >= scene_w / PITCH) {
    g_col = 0;
    ++g_row;
  }
  int x = 1 + g_col * PITCH, y = scene_h - 1 - (g_row + 1) * PITCH;
  glColor3ub(r, g, b);
  glRecti(x, y + 1, x + PITCH - 1, y + PITCH);
  ++g_col;
}

static void grey(double v) { cell(level(v), level(v), level(v)); }

static void new_row(void) {
  if (g_col > 0) ++g_row;
  g_col = 0;
}

static void show_result(GLint n) {
  new_row();
  if (n < 0) {
    cell(255, 0, 0);
  } else {
    cell(0, 255, 0);
    grey(n & 255);
    grey(n >> 8);
  }
  new_row();
}

/* §5.2: hit records within the `size` words selection wrote. */
static void show_hits(const GLuint *buf, int size) {
  int i = 0;
  while (i + 3 <= size) {
    GLuint count = buf[i];
    cell(0, 0, level(80.0 + 40.0 * count));
    grey(buf[i + 1] >> 24);
    grey(buf[i + 2] >> 24);
    i += 3;
    for (GLuint k = 0; k < count && i < size; ++k, ++i) {
      GLuint name = buf[i];
      cell(level((name * 53u) % 256u), level((name * 97u) % 256u), 200);
    }
    new_row();
  }
}

static void show_selection(GLint hits, const GLuint *buf, int size) {
  show_result(hits);
  /* On overflow every word was written; otherwise the records' own lengths. */
  int words = size;
  if (hits >= 0) {
    words = 0;
    for (GLint h = 0; h < hits; ++h) words += 3 + (int)buf[words];
  }
  show_hits(buf, words);
}

static void token_cell(GLfloat token) {
  switch ((GLint)token) {
    case GL_POINT_TOKEN: cell(255, 0, 0); break;
    case GL_LINE_TOKEN: cell(0, 255, 0); break;
    case GL_LINE_RESET_TOKEN: cell(255, 255, 0); break;
    case GL_POLYGON_TOKEN: cell(0, 0, 255); break;
    case GL_BITMAP_TOKEN: cell(255, 0, 255); break;
    case GL_DRAW_PIXEL_TOKEN: cell(0, 255, 255); break;
    case GL_COPY_PIXEL_TOKEN: cell(128, 0, 255); break;
    case GL_PASS_THROUGH_TOKEN: cell(255, 128, 0); break;
    default: cell(255, 255, 255); break;
  }
}

static int vertex_size(GLenum type) {
  switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12;
  }
}

/* Table 5.2: one vertex of `type` at v. */
static void vertex_cells(GLenum type, const GLfloat *v) {
  grey(v[0] * 255.0 / scene_w);
  grey(v[1] * 255.0 / scene_h);
  if (type == GL_2D) return;
  grey(v[2] * 255.0);
  int i = 3;
  if (type == GL_4D_COLOR_TEXTURE) grey(v[i++] * 64.0);
  if (type == GL_3D) return;
  cell(level(v[i] * 255.0), level(v[i + 1] * 255.0), level(v[i + 2] * 255.0));
  grey(v[i + 3] * 255.0);
  i += 4;
  if (type == GL_3D_COLOR) return;
  cell(level(v[i] * 255.0), level(v[i + 1] * 255.0), level(v[i + 2] * 255.0));
  grey(v[i + 3] * 255.0);
}

/* §5.3, table 5.3: the tokens in the first n values. */
static void show_feedback(GLint n, GLenum type, const GLfloat *buf) {
  show_result(n);
  int k = vertex_size(type);
  for (int i = 0; i < n;) {
    GLint token = (GLint)buf[i++];
    token_cell((GLfloat)token);
    int vertices = 0;
    switch (token) {
      case GL_PASS_THROUGH_TOKEN: grey(buf[i++] * 16.0); break;
      case GL_POLYGON_TOKEN:
        vertices = (int)buf[i++];
        grey(vertices * 16.0);
        break;
      case GL_LINE_TOKEN:
      case GL_LINE_RESET_TOKEN: vertices = 2; break;
      case GL_POINT_TOKEN:
      case GL_BITMAP_TOKEN:
      case GL_DRAW_PIXEL_TOKEN:
      case GL_COPY_PIXEL_TOKEN: vertices = 1; break;
      default: return;
    }
    for (int v = 0; v < vertices && i + k <= n; ++v, i += k) vertex_cells(type, &buf[i]);
    new_row();
  }
}

static void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

/* ---- selection ---- */

static void draw_select_name_stack(void) {
  static GLuint sel[128];
  glSelectBuffer(128, sel);
  glRenderMode(GL_SELECT);
  sc_camera(4.0);
  glInitNames();
  glPushName(1);
  glPushMatrix();
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  quad(-0.8f, -0.6f, 0.3f, 0.5f, 0.0f); /* tilted: a depth range */
  glPopMatrix();
  glPushName(10);
  glBegin(GL_LINES); /* crosses the near plane: its min depth is 0 */
  glVertex3f(0.2f, 0.1f, 0.0f);
  glVertex3f(0.1f, 0.0f, 3.6f);
  glEnd();
  glLoadName(11);
  glBegin(GL_POINTS);
  glVertex3f(0.5f, 0.5f, -2.0f); /* inside */
  glVertex3f(9.0f, 0.5f, 0.0f);  /* outside */
  glEnd();
  glPopName();
  glLoadName(2);
  glBegin(GL_TRIANGLES); /* entirely left of the view volume: no record for 2 */
  glVertex3f(-9.0f, 0.0f, 0.0f);
  glVertex3f(-8.0f, 0.0f, 0.0f);
  glVertex3f(-8.0f, 1.0f, 0.0f);
  glEnd();
  glLoadName(3);
  glBegin(GL_TRIANGLE_STRIP); /* partly outside */
  glVertex3f(1.0f, -0.5f, -1.0f);
  glVertex3f(3.0f, -0.5f, -1.0f);
  glVertex3f(1.0f, 0.3f, -1.5f);
  glVertex3f(3.0f, 0.3f, -1.5f);
  glEnd();
  glPushName(30);
  glPushName(31);
  glRasterPos3f(-0.5f, 0.6f, 1.0f); /* a valid raster position hits */
  glPopName();
  glPopName();
  glLoadName(4);
  glPushMatrix();
  glTranslatef(-0.4f, -0.3f, -3.0f);
  shape_sphere(0.6f, 16, 8, SHAPE_NO_NORMAL);
  glPopMatrix();
  GLint hits = glRenderMode(GL_RENDER);
  start_rows();
  show_selection(hits, sel, 128);
}

/* gluPickMatrix's region: the pick box of w x h pixels at (x, y) fills the view volume. */
static void pick_matrix(double x, double y, double w, double h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glTranslated((scene_w - 2.0 * x) / w, (scene_h - 2.0 * y) / h, 0.0);
  glScaled(scene_w / w, scene_h / h, 1.0);
  sc_perspective(40.0, (double)scene_w / scene_h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void pick_objects(void) {
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glInitNames();
  glPushName(0);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 4; ++i) {
      glLoadName((GLuint)(1 + j * 4 + i));
      glPushMatrix();
      glTranslatef(-1.5f + (float)i, -1.0f + (float)j, -0.5f * (float)i);
      shape_sphere(0.3f, 12, 6, SHAPE_NO_NORMAL);
      glPopMatrix();
    }
  }
}

static void draw_select_pick(void) {
  static GLuint sel[3][64];
  GLint hits[3];
  for (int p = 0; p < 3; ++p) {
    double cx = scene_w * 0.5, cy = scene_h * 0.5, size = 4.0;
    if (p == 0) cx = scene_w * 0.5 - 9.0;  /* over sphere 6 */
    if (p == 1) size = 40.0;               /* a wide box: several spheres */
    if (p == 2) cy = scene_h * 0.5 + 12.0; /* between rows: nothing */
    glSelectBuffer(64, sel[p]);
    glRenderMode(GL_SELECT);
    pick_matrix(cx, cy, size, size);
    pick_objects();
    hits[p] = glRenderMode(GL_RENDER);
  }
  start_rows();
  for (int p = 0; p < 3; ++p) show_selection(hits[p], sel[p], 64);
}

static void draw_select_overflow(void) {
  static GLuint sel[16];
  for (int i = 0; i < 16; ++i) sel[i] = 0;
  glSelectBuffer(10, sel); /* room for the first record and part of the second */
  glRenderMode(GL_SELECT);
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glPushName(5);
  quad(4, 4, 20, 20, 0.5f);
  glPushName(6);
  glPushName(7);
  quad(4, 4, 20, 20, -0.5f);
  glRasterPos3f(10.0f, 10.0f, 0.25f);
  glPopName();
  quad(4, 4, 20, 20, 0.0f);
  GLint hits = glRenderMode(GL_RENDER);
  start_rows();
  show_selection(hits, sel, 10);
  /* A second selection into the same buffer starts over. */
  glSelectBuffer(16, sel);
  glRenderMode(GL_SELECT);
  glPushName(8);
  quad(4, 4, 20, 20, 0.0f);
  hits = glRenderMode(GL_RENDER);
  glLoadIdentity();
  show_selection(hits, sel, 16);
}

/* ---- feedback ---- */

static void feed_back_some(void) {
  glBegin(GL_POINTS);
  glColor3f(1.0f, 0.5f, 0.0f);
  glTexCoord2f(0.25f, 0.75f);
  glVertex3f(10.0f, 12.0f, 0.5f);
  glVertex3f(-10.0f, 12.0f, 0.5f); /* outside: nothing */
  glEnd();
  glBegin(GL_POINTS);
  glColor3f(0.0f, 0.6f, 1.0f);
  glTexCoord4f(0.5f, 0.5f, 0.0f, 1.0f);
  glVertex3f(20.0f, 10.0f, 0.0f);
  glColor3f(0.8f, 0.8f, 0.2f);
  glVertex3f(50.0f, 30.0f, -0.5f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.4f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex3f(10.0f, 40.0f, 0.0f);
  glColor3f(0.2f, 1.0f, 0.4f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(60.0f, 44.0f, 0.5f);
  glColor3f(0.4f, 0.2f, 1.0f);
  glTexCoord2f(0.5f, 1.0f);
  glVertex3f(30.0f, 60.0f, -0.5f);
  glEnd();
}

static void feedback_pass(GLenum type, GLfloat *buf, int size, GLint *n) {
  glFeedbackBuffer(size, type, buf);
  glRenderMode(GL_FEEDBACK);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  feed_back_some();
  *n = glRenderMode(GL_RENDER);
}

static void draw_feedback_2d_3d(void) {
  static GLfloat fb2[256], fb3[256];
  GLint n2, n3;
  feedback_pass(GL_2D, fb2, 256, &n2);
  feedback_pass(GL_3D, fb3, 256, &n3);
  start_rows();
  show_feedback(n2, GL_2D, fb2);
  show_feedback(n3, GL_3D, fb3);
}

static void draw_feedback_color(void) {
  static GLfloat fb[256];
  GLint n;
  feedback_pass(GL_3D_COLOR, fb, 256, &n);
  start_rows();
  show_feedback(n, GL_3D_COLOR, fb);
}

static void draw_feedback_color_texture(void) {
  static GLfloat fb[512];
  GLint n;
  feedback_pass(GL_3D_COLOR_TEXTURE, fb, 512, &n);
  start_rows();
  show_feedback(n, GL_3D_COLOR_TEXTURE, fb);
}

/* 4D: a lit triangle and a point under a perspective projection (w is the clip w). */
static void draw_feedback_4d_lit(void) {
  static GLfloat fb[256];
  glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE, fb);
  glRenderMode(GL_FEEDBACK);
  sc_camera(4.0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_material_default(20.0f);
  glBegin(GL_TRIANGLES);
  glNormal3f(0.0f, 0.3f, 1.0f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex3f(-1.0f, -0.8f, 0.0f);
  glNormal3f(0.4f, 0.0f, 1.0f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex3f(1.0f, -0.5f, -1.0f);
  glNormal3f(-0.3f, 0.2f, 1.0f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex3f(0.0f, 0.9f, 0.5f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex3f(0.2f, 0.2f, 1.0f);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  start_rows();
  show_feedback(n, GL_4D_COLOR_TEXTURE, fb);
}

/* Polygons after clipping and culling (§5.3), drawn again from the buffer: the image does not
 * depend on how either GL splits a clipped polygon into POLYGON_TOKENs. */
static void draw_feedback_clipped(void) {
  static GLfloat fb[2048];
  glFeedbackBuffer(2048, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES); /* past the left and top edges */
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex3f(-1.6f, -0.3f, 0.0f);
  glColor3f(0.2f, 1.0f, 0.2f);
  glVertex3f(0.2f, -0.6f, 0.0f);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex3f(-0.4f, 1.7f, 0.0f);
  /* through the near plane */
  glColor3f(1.0f, 1.0f, 0.2f);
  glVertex3f(0.1f, -0.9f, 0.0f);
  glColor3f(0.2f, 1.0f, 1.0f);
  glVertex3f(0.9f, -0.8f, -2.0f);
  glColor3f(1.0f, 0.2f, 1.0f);
  glVertex3f(0.6f, 0.2f, 1.0f);
  /* clockwise: culled */
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(-0.9f, -0.9f, 0.0f);
  glVertex3f(-0.5f, -0.2f, 0.0f);
  glVertex3f(-0.2f, -0.9f, 0.0f);
  glEnd();
  glBegin(GL_POLYGON); /* a pentagon past the right edge */
  glColor3f(0.9f, 0.6f, 0.3f);
  glVertex3f(0.3f, 0.4f, 0.0f);
  glColor3f(0.3f, 0.9f, 0.6f);
  glVertex3f(1.5f, 0.5f, 0.0f);
  glColor3f(0.6f, 0.3f, 0.9f);
  glVertex3f(1.3f, 0.95f, 0.0f);
  glColor3f(0.9f, 0.9f, 0.3f);
  glVertex3f(0.7f, 0.9f, 0.0f);
  glColor3f(0.3f, 0.6f, 0.9f);
  glVertex3f(0.4f, 0.8f, 0.0f);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; n > 0 && i < n;) {
    GLint token = (GLint)fb[i++];
    if (token != GL_POLYGON_TOKEN) break;
    int count = (int)fb[i++];
    glBegin(GL_POLYGON);
    for (int v = 0; v < count; ++v, i += 7) {
      glColor4fv(&fb[i + 3]);
      glVertex2f(fb[i], fb[i + 1]);
    }
    glEnd();
  }
  if (n < 0) glClearColor(1.0f, 0.0f, 0.0f, 1.0f), glClear(GL_COLOR_BUFFER_BIT);
}

/* glPassThrough, also from a display list (with a name command, ignored outside selection),
 * and bitmaps: BITMAP_TOKEN at the raster position, none while it is invalid. */
static void draw_feedback_tokens(void) {
  static GLfloat fb[512];
  static const GLubyte bits[2] = {0xf0, 0x0f};
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPassThrough(5.0f);
  glPushName(3);
  glPassThrough(6.0f);
  glEndList();
  glFeedbackBuffer(512, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glPassThrough(1.0f);
  glCallList(list);
  glColor3f(0.2f, 0.8f, 0.6f);
  glRasterPos3f(12.0f, 50.0f, 0.5f);
  glBitmap(8, 2, 0.0f, 0.0f, 10.0f, 2.0f, bits);
  glBitmap(8, 2, 0.0f, 0.0f, 10.0f, -4.0f, bits);
  glRasterPos2f(-12.0f, 50.0f); /* invalid: no token */
  glBitmap(8, 2, 0.0f, 0.0f, 10.0f, 2.0f, bits);
  glPassThrough(3.0f);
  GLint n = glRenderMode(GL_RENDER);
  glDeleteLists(list, 1);
  glLoadIdentity();
  start_rows();
  show_feedback(n, GL_3D_COLOR, fb);
}

/* Lines: LINE_RESET_TOKEN where the stipple restarts (§3.4.2: at Begin, and before every
 * segment of LINES), LINE_TOKEN for the other segments of strips and loops. */
static void draw_feedback_line_reset(void) {
  static GLfloat fb[512];
  glFeedbackBuffer(512, GL_3D, fb);
  glRenderMode(GL_FEEDBACK);
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glBegin(GL_LINE_LOOP);
  glVertex2f(5.0f, 5.0f);
  glVertex2f(30.0f, 5.0f);
  glVertex2f(20.0f, 25.0f);
  glEnd();
  glPassThrough(2.0f);
  glBegin(GL_LINES);
  glVertex2f(5.0f, 40.0f);
  glVertex2f(40.0f, 45.0f);
  glVertex2f(45.0f, 10.0f);
  glVertex2f(60.0f, 30.0f);
  glEnd();
  glBegin(GL_LINE_STRIP);
  glVertex2f(70.0f, 10.0f);
  glVertex2f(-70.0f, 10.0f); /* clipped at the left edge */
  glVertex2f(50.0f, 50.0f);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  glLoadIdentity();
  start_rows();
  show_feedback(n, GL_3D, fb);
}

/* A feedback buffer too small: -1, and the values that fit. */
static void draw_feedback_overflow(void) {
  static GLfloat fb[64];
  for (int i = 0; i < 64; ++i) fb[i] = 0.0f;
  glFeedbackBuffer(13, GL_3D, fb);
  glRenderMode(GL_FEEDBACK);
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  feed_back_some();
  GLint n = glRenderMode(GL_RENDER);
  glLoadIdentity();
  start_rows();
  show_feedback(n, GL_3D, fb); /* shows the -1 */
  show_feedback(13, GL_3D, fb);
}

/* glDrawPixels and glCopyPixels: DRAW_PIXEL_TOKEN and COPY_PIXEL_TOKEN with the raster
 * position's coordinates and colour, nothing drawn; none while it is invalid. */
static void draw_feedback_pixel_tokens(void) {
  static GLfloat fb[256];
  static const GLubyte image[16] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  glFeedbackBuffer(256, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glColor3f(0.8f, 0.4f, 0.2f);
  glRasterPos3f(20.0f, 30.0f, 0.25f);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glPassThrough(1.0f);
  glColor3f(0.1f, 0.9f, 0.5f);
  glRasterPos3f(60.0f, 10.0f, -0.5f);
  glCopyPixels(0, 0, 4, 4, GL_COLOR);
  glCopyPixels(0, 0, 4, 4, GL_DEPTH);
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, fb);
  glRasterPos2f(-12.0f, 50.0f); /* invalid: no tokens */
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glCopyPixels(0, 0, 4, 4, GL_COLOR);
  glPassThrough(2.0f);
  GLint n = glRenderMode(GL_RENDER);
  glLoadIdentity();
  start_rows();
  show_feedback(n, GL_3D_COLOR, fb);
}

static void edge_triangle(float x0, float y0, GLboolean e0, float x1, float y1, GLboolean e1,
                          float x2, float y2, GLboolean e2) {
  glBegin(GL_TRIANGLES);
  glEdgeFlag(e0);
  glVertex2f(x0, y0);
  glEdgeFlag(e1);
  glVertex2f(x1, y1);
  glEdgeFlag(e2);
  glVertex2f(x2, y2);
  glEnd();
  glEdgeFlag(GL_TRUE);
}

/* Polygons in LINE and POINT mode (§3.5.4) are fed back as their boundary edges or the
 * vertices that start one, honouring edge flags; the stipple resets at glBegin only. */
static void draw_feedback_polygon_mode(void) {
  static GLfloat fb[512];
  glFeedbackBuffer(512, GL_3D, fb);
  glRenderMode(GL_FEEDBACK);
  glOrtho(0, scene_w, 0, scene_h, -1, 1);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  edge_triangle(5, 5, GL_TRUE, 40, 5, GL_TRUE, 40, 40, GL_TRUE);
  edge_triangle(5, 5, GL_TRUE, 40, 5, GL_FALSE, 40, 40, GL_TRUE);
  glBegin(GL_QUADS);
  glVertex3f(50, 5, 0.5f);
  glVertex3f(90, 5, 0.0f);
  glVertex3f(90, 40, -0.5f);
  glVertex3f(50, 40, 0.0f);
  glEnd();
  edge_triangle(60, 20, GL_TRUE, 120, 20, GL_TRUE, 60, 50, GL_FALSE); /* clipped at x = 96 */
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_POINT);
  edge_triangle(5, 50, GL_TRUE, 30, 50, GL_FALSE, 30, 60, GL_TRUE); /* front: filled */
  edge_triangle(5, 50, GL_TRUE, 30, 60, GL_FALSE, 30, 50, GL_TRUE); /* back: points */
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  GLint n = glRenderMode(GL_RENDER);
  glLoadIdentity();
  start_rows();
  show_feedback(n, GL_3D, fb);
}

#define RM(nm, w, h, fn, desc)                                                       \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = 16, .draw = fn, .clear = SCENE_BG,                                 \
  }

const scene render_mode_scenes[] = {
    RM("select_name_stack", 96, 64, draw_select_name_stack,
       "Hit records of the name stack (Push, Load, Pop, Init): a tilted quad, a line through the "
       "near plane, points, a strip partly outside, a raster position, a sphere; nothing for "
       "primitives outside the view volume (§5.2)."),
    RM("select_pick", 96, 64, draw_select_pick,
       "Picking with a pick-matrix projection over 12 spheres: a small box over one, a wide box "
       "over several (min and max depths), a box between them with no hit (§5.2)."),
    RM("select_overflow", 96, 64, draw_select_overflow,
       "A selection buffer of 10 words: glRenderMode returns -1 and the buffer keeps what fits; "
       "selecting again starts at the first word (§5.2)."),
    RM("feedback_2d_3d", 96, 64, draw_feedback_2d_3d,
       "Feedback of points (one outside: none) and a triangle as GL_2D and GL_3D: POINT_TOKEN "
       "and POLYGON_TOKEN with window coordinates (§5.3)."),
    RM("feedback_color", 96, 64, draw_feedback_color,
       "Feedback as GL_3D_COLOR: each vertex with its colour (§5.3, table 5.2)."),
    RM("feedback_color_texture", 96, 96, draw_feedback_color_texture,
       "Feedback as GL_3D_COLOR_TEXTURE: colours and texture coordinates (§5.3, table 5.2)."),
    RM("feedback_4d_lit", 96, 64, draw_feedback_4d_lit,
       "Feedback as GL_4D_COLOR_TEXTURE of a lit triangle and a point under perspective: "
       "clip w, lit colours, texture coordinates (§5.3, §2.14)."),
    RM("feedback_clipped", 96, 96, draw_feedback_clipped,
       "Polygons fed back after clipping (sides, near plane) and culling (one dropped), drawn "
       "again from the buffer with their fed-back colours (§5.3, §2.12)."),
    RM("feedback_tokens", 96, 64, draw_feedback_tokens,
       "glPassThrough, also from a display list; BITMAP_TOKEN with the raster position's "
       "coordinates and colour as glBitmap moves it, none while it is invalid (§5.3)."),
    {.name = "feedback_line_reset",
     .description = "Feedback of a line loop, independent lines and a clipped strip: "
                    "LINE_RESET_TOKEN for the first segment after glBegin and for every segment "
                    "of GL_LINES, LINE_TOKEN for the others (§5.3, §3.4.2).",
     .width = 96,
     .height = 64,
     .format = OSMESA_RGBA,
     .depth_bits = 16,
     .draw = draw_feedback_line_reset,
     .clear = SCENE_BG,
     .deviation = "Mesa 22 (llvmpipe) returns LINE_TOKEN for every segment; the stipple "
                  "counter restarts at glBegin and before each segment of GL_LINES (§3.4.2), "
                  "and §5.3 marks those segments with LINE_RESET_TOKEN."},
    RM("feedback_overflow", 96, 64, draw_feedback_overflow,
       "A feedback buffer of 13 values: glRenderMode returns -1, the values that fit are kept "
       "(§5.3)."),
    RM("feedback_pixel_tokens", 96, 64, draw_feedback_pixel_tokens,
       "glDrawPixels and glCopyPixels (colour and depth) in feedback: DRAW_PIXEL_TOKEN and "
       "COPY_PIXEL_TOKEN with the raster position, none while it is invalid (§5.3)."),
    {.name = "feedback_polygon_mode",
     .description = "Feedback of triangles, a quad and a clipped triangle in LINE mode and a "
                    "back face in POINT mode: LINE_RESET_TOKEN/LINE_TOKEN per boundary edge and "
                    "POINT_TOKEN per vertex starting one, edge flags honoured; a filled front "
                    "face as POLYGON_TOKEN (§5.3, §3.5.4, §2.6.2).",
     .width = 96,
     .height = 96,
     .format = OSMESA_RGBA,
     .depth_bits = 16,
     .draw = draw_feedback_polygon_mode,
     .clear = SCENE_BG,
     .deviation = "Mesa 22 (llvmpipe and softpipe) returns nothing at all for polygons in "
                  "POINT or LINE mode; §5.3 feeds back the primitives that would be "
                  "rasterized, which polygon mode makes points and lines (§3.5.4)."},
};
const int render_mode_scene_count = sizeof render_mode_scenes / sizeof render_mode_scenes[0];
