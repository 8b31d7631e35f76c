/* utahgl conformance suite: polygon rasterization options (§3.5.3-§3.5.6): antialiasing,
 * polygon modes per face, edge flags, depth offset and the polygon stipple. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>

#include "scene.h"
#include "shapes.h"

static void pixel_ortho(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void perspective(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  sc_perspective(45.0, (double)scene_w / (double)scene_h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/* One of each polygon primitive, counter-clockwise (front) in the left half and clockwise
 * (back) in the right, with smooth colours. */
static void colored_vertex(float x, float y, int i) {
  glColor3f(0.3f + 0.11f * (float)(i % 7), 1.0f - 0.13f * (float)(i % 5),
            0.2f + 0.2f * (float)(i % 4));
  glVertex2f(x, y);
}

static void primitives(float x0, float dir) {
  /* A triangle pair, a quad, a pentagon, a strip and a fan. */
  glBegin(GL_TRIANGLES);
  colored_vertex(x0, 8.5f, 0);
  colored_vertex(x0 + dir * 30.0f, 10.5f, 1);
  colored_vertex(x0 + dir * 12.0f, 36.5f, 2);
  glEnd();
  glBegin(GL_QUADS);
  colored_vertex(x0 + dir * 40.0f, 6.5f, 3);
  colored_vertex(x0 + dir * 70.0f, 9.5f, 4);
  colored_vertex(x0 + dir * 66.0f, 38.5f, 5);
  colored_vertex(x0 + dir * 38.0f, 32.5f, 6);
  glEnd();
  glBegin(GL_POLYGON);
  for (int i = 0; i < 5; ++i) {
    static const float px[5] = {0.0f, 26.0f, 34.0f, 14.0f, -4.0f};
    static const float py[5] = {48.5f, 46.5f, 68.5f, 84.5f, 70.5f};
    colored_vertex(x0 + dir * (px[i] + 6.0f), py[i], i + 2);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 8; ++i)
    colored_vertex(x0 + dir * (44.0f + 4.0f * (float)i), 50.5f + 24.0f * (float)(i % 2), i);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  colored_vertex(x0 + dir * 40.0f, 100.5f, 0);
  for (int i = 0; i < 6; ++i)
    colored_vertex(x0 + dir * (10.0f + 12.0f * (float)i), 92.5f + (float)((i * 7) % 30), i + 1);
  glEnd();
}

static void draw_modes(GLenum front, GLenum back) {
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_ortho();
  glPolygonMode(GL_FRONT, front);
  glPolygonMode(GL_BACK, back);
  primitives(4.25f, 1.0f);
  primitives(171.75f, -1.0f);
}

static void draw_front_line_back_fill(void) { draw_modes(GL_LINE, GL_FILL); }
static void draw_front_point_back_line(void) { draw_modes(GL_POINT, GL_LINE); }
static void draw_front_fill_back_point(void) { draw_modes(GL_FILL, GL_POINT); }

/* §3.5.4: POINT-mode vertices are points, so the point size and width of lines apply. */
static void draw_wide_point_line(void) {
  glPointSize(4.0f);
  glLineWidth(3.0f);
  draw_modes(GL_POINT, GL_LINE);
}

/* FRONT_AND_BACK with culling of the front faces and GL_CW as the front: only the
 * counter-clockwise, now back, primitives remain, as outlines. */
static void draw_both_culled(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_ortho();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glFrontFace(GL_CW);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glShadeModel(GL_FLAT);
  primitives(4.25f, 1.0f);
  primitives(171.75f, -1.0f);
}

/* §2.6.2: edge flags mark the outline of a concave shape cut into triangles and of a polygon
 * with hidden edges; LINE and POINT modes draw only the flagged edges and their vertices. */
static void flagged_shapes(float x0) {
  static const float sx[6] = {0.0f, 40.0f, 40.0f, 20.0f, 20.0f, 0.0f}; /* an L */
  static const float sy[6] = {0.0f, 0.0f, 14.0f, 14.0f, 40.0f, 40.0f};
  static const int tri[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}};
  /* Which triangle edges lie on the outline. */
  static const GLboolean flag[4][3] = {{GL_TRUE, GL_TRUE, GL_FALSE},
                                       {GL_FALSE, GL_TRUE, GL_FALSE},
                                       {GL_FALSE, GL_TRUE, GL_FALSE},
                                       {GL_FALSE, GL_TRUE, GL_TRUE}};
  glBegin(GL_TRIANGLES);
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = tri[t][k];
      glEdgeFlag(flag[t][k]);
      glColor3f(0.2f + 0.15f * (float)v, 0.9f, 1.0f - 0.15f * (float)v);
      glVertex2f(x0 + 4.5f + sx[v], 4.5f + sy[v]);
    }
  glEnd();
  glBegin(GL_POLYGON);
  for (int i = 0; i < 6; ++i) {
    glEdgeFlag(i % 2 ? GL_FALSE : GL_TRUE);
    glColor3f(1.0f, 0.2f + 0.13f * (float)i, 0.3f);
    glVertex2f(x0 + 30.5f + 18.0f * (float)(i == 1 || i == 2) - 6.0f * (float)(i == 4 || i == 5),
               54.5f + 10.0f * (float)i);
  }
  glEnd();
  glBegin(GL_QUADS);
  glEdgeFlag(GL_TRUE);
  glColor3f(0.4f, 0.4f, 1.0f);
  glVertex2f(x0 + 6.5f, 100.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(x0 + 40.5f, 98.5f);
  glEdgeFlag(GL_TRUE);
  glColor3f(1.0f, 1.0f, 0.4f);
  glVertex2f(x0 + 42.5f, 120.5f);
  glVertex2f(x0 + 8.5f, 122.5f);
  glEnd();
  glEdgeFlag(GL_TRUE);
}

static void draw_edge_flags(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_ortho();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  flagged_shapes(0.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  flagged_shapes(56.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  flagged_shapes(112.0f);
}

/* §2.8: the edge flag array in LINE mode. */
static void draw_edge_flag_array(void) {
  static const GLfloat v[8][2] = {{8.5f, 8.5f},   {60.5f, 12.5f}, {64.5f, 60.5f},  {12.5f, 56.5f},
                                  {80.5f, 20.5f}, {120.5f, 8.5f}, {110.5f, 70.5f}, {84.5f, 60.5f}};
  static const GLboolean flags[8] = {GL_TRUE,  GL_FALSE, GL_TRUE, GL_TRUE,
                                     GL_FALSE, GL_TRUE,  GL_TRUE, GL_FALSE};
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_ortho();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1.0f, 0.9f, 0.3f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEdgeFlagPointer(0, flags);
  glDrawArrays(GL_QUADS, 0, 8);
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

/* §3.5.5: the lit outline of a sphere over its own fill, pulled forward by the line offset;
 * and a second sphere whose fill is pushed back instead. */
static void draw_offset_line(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  perspective();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.5f, 1.0f, 0.0f);
  sc_material_default(20.0f);
  glPushMatrix();
  glTranslatef(-1.1f, 0.0f, -5.0f);
  shape_sphere(0.9f, 16, 8, 0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -2.0f);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.3f, 0.1f, 1.0f);
  shape_sphere(0.9f, 16, 8, 0);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.1f, 0.0f, -5.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  sc_material_default(20.0f);
  shape_sphere(0.9f, 16, 8, 0);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  sc_mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 1.0f, 0.3f, 1.0f);
  shape_sphere(0.9f, 16, 8, 0);
  glPopMatrix();
}

/* §3.5.5: the vertices of a lit sphere as points over its own fill, in front through the
 * point offset; beside it, the same without the offset, where the depth test (LESS) hides
 * the points not nearer than the fill at their pixel. */
static void draw_offset_point(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  perspective();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.5f, 1.0f, 0.0f);
  for (int i = 0; i < 2; ++i) {
    glPushMatrix();
    glTranslatef(i ? 1.1f : -1.1f, 0.0f, -5.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    sc_material_default(20.0f);
    shape_sphere(0.9f, 20, 10, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    if (i == 0) glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(-2.0f, -4.0f);
    sc_mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.9f, 0.1f, 1.0f);
    shape_sphere(0.9f, 20, 10, 0);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPopMatrix();
  }
}

/* §3.5.5: coplanar and slanted rectangles decided by the offset alone (depth test LESS):
 * factor only, units only, both, and negative values. */
static void offset_panel(int i, float factor, float units) {
  sc_panel(i, 4, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.6, 1.6, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(55.0f, 1.0f, 0.3f, 0.0f);
  glColor3f(0.9f, 0.3f, 0.2f);
  glRectf(-1.0f, -1.5f, 1.0f, 1.5f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(factor, units);
  glColor3f(0.2f, 0.9f, 0.4f);
  glRectf(-0.8f, -1.3f, 0.8f, 1.3f);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

static void draw_offset_fill(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  offset_panel(0, -1.0f, 0.0f);
  offset_panel(1, 0.0f, -4.0f);
  offset_panel(2, -0.5f, -1.0f);
  offset_panel(3, 1.0f, 1.0f); /* pushed back: hidden */
}

/* §3.5.6: stipples anchored at window (0, 0), unpacked with the unpack state. */
static void stipple_pattern(GLubyte pattern[128], int kind) {
  for (int y = 0; y < 32; ++y)
    for (int b = 0; b < 4; ++b) {
      GLubyte v;
      switch (kind) {
        case 0: v = (GLubyte)((y / 4) % 2 ? 0xf0 : 0x0f); break;              /* checks */
        case 1: v = (GLubyte)(0x80u >> ((y + b * 8) % 8)); break;             /* diagonal */
        default: v = (GLubyte)(y < 16 ? (b < 2 ? 0xff : 0x11) : 0xa5); break; /* blocks */
      }
      pattern[y * 4 + b] = v;
    }
}

static void draw_stipple(void) {
  GLubyte pattern[128];
  GLubyte padded[40 * 8];
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_ortho();
  glEnable(GL_POLYGON_STIPPLE);
  stipple_pattern(pattern, 0);
  glPolygonStipple(pattern);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex2f(3.0f, 3.0f);
  glColor3f(0.2f, 1.0f, 0.2f);
  glVertex2f(77.0f, 10.0f);
  glColor3f(0.2f, 0.2f, 1.0f);
  glVertex2f(30.0f, 90.0f);
  glEnd();
  /* The same bytes read LSB first. */
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  stipple_pattern(pattern, 1);
  glPolygonStipple(pattern);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glColor3f(1.0f, 1.0f, 0.3f);
  glRectf(83.0f, 5.0f, 157.0f, 60.0f);
  /* From a wider image: rows of 40 pixels (alignment 8), skipping 3 rows and 5 pixels. */
  stipple_pattern(pattern, 2);
  for (int i = 0; i < (int)sizeof padded; ++i) padded[i] = (GLubyte)(i * 29 + 7);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
  glPolygonStipple(padded);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glBegin(GL_QUADS);
  glColor3f(0.3f, 1.0f, 1.0f);
  glVertex2f(85.0f, 66.0f);
  glColor3f(1.0f, 0.3f, 1.0f);
  glVertex2f(155.0f, 70.0f);
  glVertex2f(150.0f, 125.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(90.0f, 120.0f);
  glEnd();
  /* Lines and points are not stippled, nor are LINE-mode polygons (§3.5.4). */
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(0.9f, 0.9f, 0.9f);
  glRectf(10.5f, 100.5f, 70.5f, 124.5f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glBegin(GL_LINES);
  glVertex2f(40.5f, 40.5f);
  glVertex2f(78.5f, 98.5f);
  glEnd();
}

/* A stippled, lit torus in perspective: the pattern stays fixed on the window. */
static void draw_stipple_lit(void) {
  GLubyte pattern[128];
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  perspective();
  stipple_pattern(pattern, 2);
  glPolygonStipple(pattern);
  glEnable(GL_POLYGON_STIPPLE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  sc_material_default(30.0f);
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  shape_torus(1.1f, 0.5f, 32, 12, 0);
}

/* LINE mode polygons cut by a client clip plane and the near plane: the new edges along the
 * client plane are boundary edges (§2.12). */
static void draw_line_mode_clip_plane(void) {
  const GLdouble eq[4] = {1.0, 0.3, 0.0, 0.2};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  perspective();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glClipPlane(GL_CLIP_PLANE0, eq);
  glEnable(GL_CLIP_PLANE0);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glRotatef(35.0f, 1.0f, 0.5f, 0.0f);
  shape_torus(1.1f, 0.5f, 18, 8, SHAPE_COLOR | SHAPE_NO_NORMAL);
}

/* §5.4: the state commands compiled into a display list, executed under another model-view
 * matrix: the clip plane takes the one in force when the list runs (§2.12). */
static void draw_list(void) {
  GLubyte pattern[128];
  const GLdouble eq[4] = {1.0, -1.0, 0.0, 40.0}; /* y <= x + 40 */
  const GLuint list = glGenLists(1);
  stipple_pattern(pattern, 0);
  glNewList(list, GL_COMPILE);
  glClipPlane(GL_CLIP_PLANE1, eq);
  glEnable(GL_CLIP_PLANE1);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonStipple(pattern);
  glEndList();
  glClear(GL_COLOR_BUFFER_BIT);
  pixel_ortho();
  glPushMatrix();
  glTranslatef(-20.0f, 0.0f, 0.0f); /* the plane becomes y <= x + 60 */
  glCallList(list);
  glPopMatrix();
  /* Drawn outside the list: Mesa turns compiled polygons into triangles of its own. */
  primitives(4.25f, 1.0f);
  primitives(171.75f, -1.0f);
  /* The stipple the list set, on a filled rectangle. */
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonMode(GL_FRONT, GL_FILL);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(70.0f, 100.0f, 110.0f, 125.0f);
  glDeleteLists(list, 1);
}

/* §2.12: a LINE-mode polygon cut by the near plane gains an edge along it, a boundary edge. */
static void draw_line_mode_near(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.9f, 0.2f);
  glVertex3f(-1.2f, -0.9f, -3.0f);
  glVertex3f(1.1f, -0.7f, -3.5f);
  glVertex3f(0.1f, 0.6f, -1.0f); /* in front of the near plane z = -2 */
  glEnd();
}

/* --- polygon_mode_point_attenuated ----------------------------------------------------- */
/* POINT-mode quads receding along the view axis (orthographic, so the eye distance is nearly
 * |z_eye| everywhere, which is what Mesa attenuates with) with distance attenuation: each vertex
 * takes its own derived size (§3.3, §3.5.4). */
static void draw_point_attenuated(void) {
  static const GLfloat attenuation[3] = {0.4f, 0.01f, 0.0f};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 400.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(9.0f); /* derived sizes 4.9 to 13.7, none near a half */
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    const float z0 = -6.0f - 37.0f * (float)i, z1 = z0 - 17.0f;
    const float x = -0.8f + 0.42f * (float)i;
    glColor3f(1.0f, 0.3f + 0.15f * (float)i, 0.2f);
    glVertex3f(x, -0.7f, z0);
    glVertex3f(x + 0.3f, -0.7f, z0);
    glVertex3f(x + 0.3f, 0.1f + 0.1f * (float)i, z1);
    glVertex3f(x, 0.1f + 0.1f * (float)i, z1);
  }
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor3f(0.3f, 0.9f, 1.0f);
  glVertex3f(-0.7f, 0.5f, -3.0f);
  glVertex3f(0.6f, 0.45f, -120.0f);
  glVertex3f(-0.1f, 0.85f, -300.0f);
  glEnd();
}

/* --- polygon_mode_line_stipple ------------------------------------------------------------ */
/* LINE-mode polygons with a line stipple: the counter restarts with each polygon (a triangle of
 * a series, strip or fan, a quad, the polygon of POLYGON) and runs on around its boundary edges,
 * connected segments (§3.4.2, §3.5.4). The buffer is a power of two and every edge spans whole
 * pixels along its major axis, so each adds exactly its length to the count. */
static void line_polygon(GLenum mode, const float *xy, int n, float x0, float y0) {
  glBegin(mode);
  for (int i = 0; i < n; ++i) {
    glColor3f(0.4f + 0.08f * (float)i, 1.0f - 0.07f * (float)i, 0.5f);
    glVertex2f(x0 + xy[2 * i], y0 + xy[2 * i + 1]);
  }
  glEnd();
}

static const float strip_xy[] = {0, 0, 0, 18, 14, 0, 14, 18, 28, 0, 28, 18, 42, 0, 42, 18};

static void line_stipple_frame(void) {
  glViewport(0, 0, scene_w, scene_h);
  pixel_ortho();
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_LINE_STIPPLE);
}

static void draw_line_stipple_polygons(void) {
  static const float triangles[] = {0, 0, 20, 0, 0, 22, 26, 0, 46, 0, 46, 19};
  static const float quads[] = {0, 0, 21, 0, 21, 17, 0, 17, 27, 0, 50, 0, 50, 25, 27, 25};
  static const float pentagon[] = {0, 0, 24, 0, 30, 14, 12, 26, -6, 14};
  static const float fan[] = {0, 0, 24, 0, 20, 15, 8, 22, -5, 17};
  line_stipple_frame();
  glLineStipple(1, 0x0f3f);
  line_polygon(GL_TRIANGLES, triangles, 6, 4.5f, 4.5f);
  line_polygon(GL_QUADS, quads, 8, 62.5f, 4.5f);
  glLineStipple(2, 0x3f27);
  line_polygon(GL_POLYGON, pentagon, 5, 12.5f, 40.5f);
  line_polygon(GL_TRIANGLE_STRIP, strip_xy, 8, 62.5f, 40.5f);
  line_polygon(GL_TRIANGLE_FAN, fan, 5, 12.5f, 84.5f);
  line_polygon(GL_QUAD_STRIP, strip_xy, 8, 62.5f, 84.5f);
}

/* --- polygon_smooth_* ------------------------------------------------------------------- */
/* §3.5.3: with POLYGON_SMOOTH a polygon makes a fragment at every pixel its interior meets,
 * its alpha multiplied by the area covered (§3.11 coverage). */
static void smooth_vertex(float x, float y, float a) {
  /* Colours affine in the position, so that any split of a quad interpolates alike. */
  glColor4f(x / (float)scene_w, y / (float)scene_h, 0.6f, a);
  glVertex2f(x, y);
}

/* Interior pixels: a smooth quad over the whole viewport (its edges lie outside), and smooth
 * polygons seen only through scissor boxes inside them. The diagonals that split the quad and
 * the polygons are not edges, so every pixel here is wholly covered: coverage 1 keeps alpha
 * exactly, and the result is that of aliased polygons. */
static void draw_smooth_interior(void) {
  pixel_ortho();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_QUADS);
  smooth_vertex(-9.0f, -7.0f, 0.6f);
  smooth_vertex((float)scene_w + 5.0f, -7.0f, 0.6f);
  smooth_vertex((float)scene_w + 5.0f, (float)scene_h + 11.0f, 0.6f);
  smooth_vertex(-9.0f, (float)scene_h + 11.0f, 0.6f);
  glEnd();
  glEnable(GL_SCISSOR_TEST);
  glScissor(20, 18, 40, 34);
  glBegin(GL_POLYGON); /* a hexagon around (40, 35) */
  for (int i = 0; i < 6; ++i) {
    static const float px[6] = {40.0f, 68.3f, 71.0f, 42.0f, 9.5f, 12.0f};
    static const float py[6] = {4.2f, 16.0f, 52.7f, 66.1f, 55.0f, 14.4f};
    glColor4f(0.1f + 0.15f * (float)i, 0.9f - 0.1f * (float)i, 0.3f, 0.7f);
    glVertex2f(px[i], py[i]);
  }
  glEnd();
  glScissor(90, 20, 28, 60);
  glBegin(GL_QUADS); /* a tilted quad with its own colours */
  glColor4f(1.0f, 0.2f, 0.2f, 0.45f);
  glVertex2f(90.3f, 6.1f);
  glColor4f(0.2f, 1.0f, 0.2f, 0.8f);
  glVertex2f(124.6f, 14.2f);
  glColor4f(0.2f, 0.2f, 1.0f, 0.9f);
  glVertex2f(118.1f, 90.4f);
  glColor4f(1.0f, 1.0f, 0.2f, 0.3f);
  glVertex2f(78.2f, 84.9f);
  glEnd();
}

/* Front to back with SRC_ALPHA_SATURATE, ONE into a black, transparent buffer: each pixel takes
 * what coverage is left, so shared and overlapping edges compose without seams. */
static void draw_smooth_saturate(void) {
  pixel_ortho();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 0.8f, 0.2f, 1.0f);
  glVertex2f(8.3f, 10.6f);
  glVertex2f(60.9f, 22.1f);
  glVertex2f(21.4f, 70.2f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN); /* behind it: a fan whose shared edges must not show */
  glColor4f(0.2f, 0.6f, 1.0f, 1.0f);
  glVertex2f(52.5f, 52.2f);
  for (int i = 0; i < 7; ++i) {
    static const float px[7] = {90.1f, 82.4f, 58.7f, 30.2f, 22.9f, 35.5f, 70.8f};
    static const float py[7] = {40.3f, 78.6f, 90.1f, 84.4f, 55.0f, 24.2f, 18.9f};
    glVertex2f(px[i], py[i]);
  }
  glEnd();
  glBegin(GL_QUADS);
  glColor4f(0.4f, 1.0f, 0.4f, 1.0f);
  glVertex2f(70.2f, 4.4f);
  glVertex2f(122.7f, 12.8f);
  glVertex2f(118.3f, 60.1f);
  glVertex2f(80.6f, 50.9f);
  glEnd();
}

/* SRC_ALPHA, ONE_MINUS_SRC_ALPHA over the background: slivers, a thin quad and a polygon whose
 * edges are all antialiased, its diagonals not. */
static void draw_smooth_blend(void) {
  pixel_ortho();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_POLYGON);
  for (int i = 0; i < 7; ++i) {
    const float t = 0.8975979f * (float)i; /* 2 pi / 7 */
    glColor4f(1.0f, 0.4f + 0.08f * (float)i, 0.2f, 1.0f);
    glVertex2f(36.0f + 30.0f * cosf(t), 60.0f + 30.0f * sinf(t));
  }
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glVertex2f(74.2f, 6.3f);
  glVertex2f(122.8f, 11.9f);
  glVertex2f(75.1f, 9.8f);
  glColor4f(0.3f, 1.0f, 0.6f, 0.8f);
  glVertex2f(80.4f, 20.1f);
  glVertex2f(84.9f, 90.7f);
  glVertex2f(79.2f, 88.3f);
  glEnd();
  glBegin(GL_QUADS);
  glColor4f(0.6f, 0.7f, 1.0f, 1.0f);
  glVertex2f(92.6f, 24.3f);
  glVertex2f(96.1f, 25.2f);
  glVertex2f(118.4f, 86.6f);
  glVertex2f(114.0f, 87.9f);
  glEnd();
}

#define POLY(nm, w, h, depth, fn, desc)                                              \
  {                                                                                  \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, \
    .depth_bits = depth, .draw = fn, .clear = SCENE_BG                               \
  }

const scene polygon_scenes[] = {
    POLY("polygon_mode_line_fill", 176, 128, 0, draw_front_line_back_fill,
         "Front faces as outlines, back faces filled, for every polygon primitive (§3.5.4)."),
    POLY("polygon_mode_point_line", 176, 128, 0, draw_front_point_back_line,
         "Front faces as vertex points, back faces as outlines (§3.5.4)."),
    POLY("polygon_mode_fill_point", 176, 128, 0, draw_front_fill_back_point,
         "Front faces filled, back faces as vertex points (§3.5.4)."),
    POLY("polygon_mode_wide", 176, 128, 0, draw_wide_point_line,
         "Front faces as 4-pixel points, back faces as 3-pixel-wide outlines: point and line "
         "attributes apply to the modes (§3.3, §3.4.2, §3.5.4)."),
    POLY("polygon_mode_culled", 176, 128, 0, draw_both_culled,
         "FRONT_AND_BACK LINE after culling with a clockwise front face, flat shaded (§3.5.1, "
         "§3.5.4)."),
    POLY("polygon_edge_flags", 176, 128, 0, draw_edge_flags,
         "Edge flags hide the inner edges of triangles, a polygon and a quad in LINE and POINT "
         "modes and change nothing in FILL mode (§2.6.2, §3.5.4)."),
    POLY("polygon_edge_flag_array", 128, 80, 0, draw_edge_flag_array,
         "The edge flag array decides the drawn edges of quads in LINE mode (§2.8, §3.5.4)."),
    POLY("polygon_offset_line", 176, 112, 24, draw_offset_line,
         "Lit sphere outlines drawn over their fill with a line offset, and fills pushed back "
         "behind their outlines (§3.5.5)."),
    POLY("polygon_offset_point", 176, 112, 24, draw_offset_point,
         "Lit sphere vertices as points over their fill: with the point offset all show; "
         "without it only those nearer than the fill at their pixel (§3.5.4, §3.5.5)."),
    POLY("polygon_offset_fill", 192, 96, 24, draw_offset_fill,
         "Coplanar slanted rectangles ordered by the fill offset: factor, units, both, and a "
         "positive offset that hides (§3.5.5)."),
    POLY("polygon_offset_fill_16", 192, 96, 16, draw_offset_fill,
         "The fill offset with a 16-bit depth buffer, whose r is larger (§3.5.5)."),
    POLY("polygon_stipple", 160, 128, 0, draw_stipple,
         "Polygon stipples anchored at the window origin, unpacked MSB first, LSB first and "
         "from a wider image with skips; lines and LINE-mode polygons are not stippled "
         "(§3.5.6, §3.6.4)."),
    POLY("polygon_stipple_lit", 160, 128, 24, draw_stipple_lit,
         "A stipple over a lit, depth-tested torus stays fixed in window space (§3.5.6)."),
    POLY("polygon_list", 176, 128, 0, draw_list,
         "Clip plane, polygon mode and stipple compiled into a display list; the plane is "
         "transformed when the list executes, the stipple then fills a rectangle (§5.4, §2.12, "
         "§3.5.4, §3.5.6)."),
    {.name = "polygon_mode_near_edge",
     .description = "A LINE-mode triangle cut by the near plane shows the new edge along it "
                    "(§2.12: edges made by clipping are boundary edges; §3.5.4).",
     .width = 96,
     .height = 96,
     .format = OSMESA_RGBA,
     .depth_bits = 0,
     .draw = draw_line_mode_near,
     .deviation = "Mesa's draw module flags only the edges made by client clip planes as "
                  "boundary edges, not those along the view volume's planes, so it leaves out "
                  "the edge along the near plane; §2.12 says every edge introduced by clipping "
                  "is a boundary edge.",
     .clear = SCENE_BG},
    POLY("polygon_mode_clip_plane", 160, 128, 0, draw_line_mode_clip_plane,
         "A torus in LINE (front) and POINT (back) modes cut by a client clip plane: the "
         "edges along the plane are boundary edges (§2.12, §3.5.4)."),
    POLY("polygon_mode_point_attenuated", 128, 128, 0, draw_point_attenuated,
         "POINT-mode polygons with distance attenuation: each vertex is drawn with its own "
         "derived point size (§3.3, §3.5.4)."),
    POLY("polygon_mode_line_stipple", 128, 128, 0, draw_line_stipple_polygons,
         "LINE-mode polygons with a line stipple: the counter restarts with every polygon (each "
         "triangle of a series, strip or fan, each quad, the pentagon) and runs on around its "
         "edges (§3.4.2, §3.5.4)."),
    POLY("polygon_smooth_interior", 128, 96, 0, draw_smooth_interior,
         "POLYGON_SMOOTH away from edges: wholly covered pixels keep their alpha (coverage 1), "
         "and the diagonals splitting quads and polygons leave no seam (§3.5.3, §4.1.7)."),
    {.name = "polygon_smooth_saturate",
     .description = "Antialiased polygons drawn front to back with SRC_ALPHA_SATURATE, ONE: "
                    "edges blend by their covered area, shared fan edges show no seam "
                    "(§3.5.3, §4.1.7).",
     .width = 128,
     .height = 96,
     .format = OSMESA_RGBA,
     .draw = draw_smooth_saturate,
     .deviation = "Mesa's llvmpipe ignores POLYGON_SMOOTH and draws the polygons aliased; §3.5.3 "
                  "asks for a fragment wherever the polygon meets the pixel square, its alpha "
                  "multiplied by the covered area.",
     .clear = {0.0f, 0.0f, 0.0f, 0.0f}},
    {.name = "polygon_smooth_blend",
     .description = "Antialiased slivers, a thin quad and a heptagon blended with SRC_ALPHA, "
                    "ONE_MINUS_SRC_ALPHA: edge pixels take the covered area as alpha (§3.5.3).",
     .width = 128,
     .height = 96,
     .format = OSMESA_RGBA,
     .draw = draw_smooth_blend,
     .deviation = "Mesa's llvmpipe ignores POLYGON_SMOOTH and draws the polygons aliased; §3.5.3 "
                  "asks for a fragment wherever the polygon meets the pixel square, its alpha "
                  "multiplied by the covered area.",
     .clear = SCENE_BG},
};
const int polygon_scene_count = sizeof polygon_scenes / sizeof polygon_scenes[0];
