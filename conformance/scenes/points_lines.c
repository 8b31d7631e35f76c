/* utahgl conformance suite: wide aliased points and lines (§3.3, §3.4.2), the line stipple
 * (§3.4.2) and the point parameters of GL 1.4 (§3.3). Most scenes work in window coordinates
 * (glOrtho over the buffer), so that vertex positions name pixel centres, corners and the
 * fractions in between exactly. The buffers' sizes are powers of two: Mesa's viewport
 * transform then reproduces those positions exactly, where the diamond-exit rule and the
 * stipple counter (llvmpipe counts ceil(length) per segment) would otherwise flip on its
 * rounding. */
#define GL_GLEXT_PROTOTYPES 1
#include <math.h>

#include "scene.h"

/* x and y in window pixels. */
static void window_frame(void) {
  glViewport(0, 0, scene_w, scene_h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, scene_w, 0.0, scene_h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void segment(GLenum mode, float x0, float y0, float x1, float y1) {
  glBegin(mode);
  glColor3f(1.0f, 0.8f, 0.2f);
  glVertex2f(x0, y0);
  glColor3f(0.2f, 1.0f, 0.6f);
  glVertex2f(x1, y1);
  glEnd();
}

/* --- line_widths ------------------------------------------------------------------------- */
/* Widths 1 to 7 and fractional ones (0.4, 1.5, 2.5, 3.49) on horizontal, vertical and slanted
 * segments whose ends sit on pixel centres, corners and in between. */
static void draw_line_widths(void) {
  static const float widths[] = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 7.0f, 0.4f, 1.5f, 2.5f, 3.49f};
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < 10; ++i) {
    const float x = 6.0f + 15.0f * (float)i, f = 0.25f * (float)(i % 4);
    glLineWidth(widths[i]);
    segment(GL_LINES, x + f, 8.5f, x + 9.0f + f, 8.5f + f);   /* x-major, nearly flat */
    segment(GL_LINES, x + 0.5f, 20.0f, x + 0.5f, 44.0f + f);  /* vertical */
    segment(GL_LINES, x + f, 50.0f, x + 11.0f, 80.0f - f);    /* y-major, steep */
    segment(GL_LINES, x + 10.5f, 86.0f, x + 0.5f + f, 95.0f); /* backwards, 45 degrees-ish */
  }
}

/* --- line_wide_strips -------------------------------------------------------------------- */
/* A wide line strip (a zigzag) and a wide line loop (a star) at widths 3 and 6: the joins of
 * consecutive segments overlap or leave notches exactly as each segment's own rule says. */
static void star_loop(float cx, float cy, float r) {
  static const float k[5][2] = {
      {0.0f, 1.0f}, {0.59f, -0.81f}, {-0.95f, 0.31f}, {0.95f, 0.31f}, {-0.59f, -0.81f}};
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 5; ++i) {
    glColor3f(0.3f + 0.15f * (float)i, 0.9f - 0.1f * (float)i, 0.4f);
    glVertex2f(cx + r * k[i][0], cy + r * k[i][1]);
  }
  glEnd();
}

static void zigzag(float x, float y, int n) {
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < n; ++i) {
    glColor3f(1.0f, 0.2f * (float)(i % 5), 0.5f);
    glVertex2f(x + 11.3f * (float)i, y + ((i % 2) ? 17.6f : 0.3f));
  }
  glEnd();
}

static void draw_line_wide_strips(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(3.0f);
  zigzag(6.0f, 6.0f, 7);
  star_loop(110.0f, 28.0f, 22.0f);
  glLineWidth(6.0f);
  zigzag(6.2f, 52.4f, 7);
  star_loop(110.3f, 72.6f, 20.0f);
}

/* --- line_stipple_patterns --------------------------------------------------------------- */
/* Patterns and factors (1, 2, 3, 7, 256 and out-of-range 0 and 300, clamped to [1, 256]) on
 * horizontal, vertical and 45-degree segments drawn both ways. */
static void draw_line_stipple_patterns(void) {
  static const GLushort patterns[] = {0xaaaa, 0x0f0f, 0x1c47, 0x00ff, 0x8001, 0xfff0};
  static const GLint factors[] = {1, 2, 3, 7, 0, 300};
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  for (int i = 0; i < 6; ++i) {
    const float y = 4.5f + 6.0f * (float)i;
    glLineStipple(factors[i], patterns[i]);
    segment(GL_LINES, 4.5f, y, 92.5f, y);
    segment(GL_LINES, 124.5f, y + 2.0f, 96.5f, y + 2.0f); /* right to left */
    segment(GL_LINES, 4.5f + 8.0f * (float)i, 44.0f, 4.5f + 8.0f * (float)i, 92.0f);
    segment(GL_LINES, 60.0f + 10.0f * (float)i, 92.0f, 60.0f + 10.0f * (float)i + 30.0f, 62.0f);
  }
  glLineStipple(256, 0x5555); /* factor 256: the first 256 fragments take bit 0 */
  segment(GL_LINES, 52.5f, 44.5f, 126.5f, 44.5f);
}

/* --- line_stipple_reset ------------------------------------------------------------------ */
/* The stipple counter restarts for every segment of GL_LINES, runs on through the segments of
 * a GL_LINE_STRIP and through a GL_LINE_LOOP's closing segment, and restarts at each glBegin.
 * Segment lengths are whole pixels, so every segment adds exactly its length to the count. */
static void steps(GLenum mode, float x, float y, int n) {
  glBegin(mode);
  for (int i = 0; i < n; ++i) {
    glColor3f(0.4f + 0.1f * (float)i, 1.0f, 0.8f - 0.1f * (float)i);
    glVertex2f(x + 13.0f * (float)((i + 1) / 2), y + 9.0f * (float)(i / 2));
  }
  glEnd();
}

static void draw_line_stipple_reset(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x3f27);
  steps(GL_LINES, 4.5f, 4.5f, 6);
  steps(GL_LINE_STRIP, 4.5f, 34.5f, 7);
  steps(GL_LINE_STRIP, 64.5f, 34.5f, 4); /* a second Begin: the count starts again */
  steps(GL_LINE_STRIP, 103.5f, 34.5f, 4);
  glBegin(GL_LINE_LOOP);
  glColor3f(1.0f, 0.5f, 0.2f);
  glVertex2f(70.5f, 4.5f);
  glVertex2f(120.5f, 4.5f);
  glVertex2f(120.5f, 27.5f);
  glVertex2f(70.5f, 27.5f);
  glEnd();
  glLineStipple(1, 0x00ff); /* a closed square as a strip and as a loop */
  glBegin(GL_LINE_STRIP);
  glVertex2f(4.5f, 66.5f);
  glVertex2f(34.5f, 66.5f);
  glVertex2f(34.5f, 92.5f);
  glVertex2f(4.5f, 92.5f);
  glVertex2f(4.5f, 66.5f);
  glEnd();
  glBegin(GL_LINE_LOOP);
  glVertex2f(44.5f, 66.5f);
  glVertex2f(74.5f, 66.5f);
  glVertex2f(74.5f, 92.5f);
  glVertex2f(44.5f, 92.5f);
  glEnd();
}

/* --- line_stipple_wide ------------------------------------------------------------------- */
/* Wide stippled lines: the whole column (row) of w fragments goes with the stipple bit of the
 * width-one fragment (§3.4.2), for widths 2 to 5 along both axes and on slants. */
static void draw_line_stipple_wide(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  for (int i = 0; i < 4; ++i) {
    const float w = 2.0f + (float)i, y = 8.5f + 12.0f * (float)i;
    glLineWidth(w);
    glLineStipple(1 + i, (GLushort)(0x0f0f << i));
    segment(GL_LINES, 6.5f, y, 70.5f, y);
    segment(GL_LINES, 80.5f + 12.0f * (float)i, 4.5f, 80.5f + 12.0f * (float)i, 52.5f);
    segment(GL_LINE_STRIP, 6.0f + 30.0f * (float)i, 60.0f, 30.0f + 30.0f * (float)i, 92.0f);
  }
}

/* --- point_sizes ------------------------------------------------------------------------- */
/* Sizes 1 to 8, fractional 0.3, 1.5, 2.5 and 3.49, and 40, at pixel centres, pixel corners and
 * in between: odd sizes centre on the pixel holding the point, even ones on the nearest corner
 * (§3.3). */
static void draw_point_sizes(void) {
  static const float sizes[] = {1, 2, 3, 4, 5, 6, 7, 8, 0.3f, 1.5f, 2.5f, 3.49f};
  static const float offsets[] = {0.5f, 0.0f, 0.25f, 0.75f, 0.49f, 0.51f};
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < 12; ++i) {
    glPointSize(sizes[i]);
    glBegin(GL_POINTS);
    for (int j = 0; j < 6; ++j) {
      glColor3f(0.2f + 0.06f * (float)i, 1.0f - 0.1f * (float)j, 0.5f);
      glVertex2f(6.0f + 10.0f * (float)i + offsets[j], 6.0f + 11.0f * (float)j + offsets[5 - j]);
    }
    glEnd();
  }
  glPointSize(40.0f);
  glBegin(GL_POINTS);
  glColor3f(0.9f, 0.3f, 0.3f);
  glVertex2f(140.3f, 48.6f);
  glEnd();
}

/* --- point_attenuation ------------------------------------------------------------------- */
/* Points at eye distances 1.5 to 19.5 on the view axis, each row sized by another distance
 * attenuation (constant, linear, quadratic, mixed; §3.3). The projection moves each point to
 * its place in the window, so that in eye coordinates all of them lie on the axis, where the
 * distance is |z| (Mesa's approximation of it, see point_attenuation_off_axis). */
static void attenuated_row(float y, const GLfloat *abc, float size) {
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, abc);
  glPointSize(size);
  for (int i = 0; i < 10; ++i) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(-0.86f + 0.19f * (float)i, y, 0.0f);
    glOrtho(-1.0, 1.0, -1.0, 1.0, 0.0, 100.0);
    glBegin(GL_POINTS);
    glColor3f(1.0f - 0.08f * (float)i, 0.5f, 0.2f + 0.08f * (float)i);
    glVertex3f(0.0f, 0.0f, -1.5f - 2.0f * (float)i);
    glEnd();
  }
}

static void draw_point_attenuation(void) {
  static const GLfloat constant[3] = {0.25f, 0.0f, 0.0f}, linear[3] = {0.0f, 0.5f, 0.0f},
                       quadratic[3] = {0.0f, 0.0f, 0.05f}, mixed[3] = {1.0f, 0.1f, 0.01f};
  glViewport(0, 0, scene_w, scene_h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClear(GL_COLOR_BUFFER_BIT);
  attenuated_row(0.7f, constant, 6.0f);
  attenuated_row(0.25f, linear, 8.0f);
  attenuated_row(-0.2f, quadratic, 6.0f);
  attenuated_row(-0.65f, mixed, 12.0f);
}

/* --- point_attenuation_off_axis ---------------------------------------------------------- */
/* §3.3: d is the eye's distance to the point. Mesa (ffvertex_prog) uses |z_eye| instead, which
 * is d only on the view axis; here points lie off it, at (x, y, -2). The reference draws each
 * point unattenuated at the size the specification derives. */
static const float k_off_axis[6][2] = {{-1.6f, 1.2f},  {0.0f, 1.0f},  {1.5f, 1.5f},
                                       {-1.2f, -1.4f}, {0.3f, -0.4f}, {1.8f, -1.0f}};

static void off_axis_frame(void) {
  glViewport(0, 0, scene_w, scene_h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClear(GL_COLOR_BUFFER_BIT);
}

static void off_axis_point(int i) {
  glBegin(GL_POINTS);
  glColor3f(0.3f + 0.12f * (float)i, 0.9f, 0.4f);
  glVertex3f(k_off_axis[i][0], k_off_axis[i][1], -2.0f);
  glEnd();
}

static void draw_point_attenuation_off_axis(void) {
  static const GLfloat quadratic[3] = {0.0f, 0.0f, 0.04f};
  off_axis_frame();
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPointSize(4.0f);
  for (int i = 0; i < 6; ++i) off_axis_point(i);
}

static void reference_point_attenuation_off_axis(void) {
  off_axis_frame();
  for (int i = 0; i < 6; ++i) {
    const float x = k_off_axis[i][0], y = k_off_axis[i][1];
    const float d2 = x * x + y * y + 4.0f;
    glPointSize(4.0f / sqrtf(0.04f * d2));
    off_axis_point(i);
  }
}

/* --- point_size_clamp -------------------------------------------------------------------- */
/* POINT_SIZE_MIN and POINT_SIZE_MAX clamp the derived size, attenuated or not; a size below 1
 * still draws one pixel; the fade threshold changes nothing without multisampling (§3.3). */
static void row(float y, float size) {
  glPointSize(size);
  glBegin(GL_POINTS);
  for (int i = 0; i < 6; ++i) {
    glColor3f(0.3f + 0.1f * (float)i, 0.9f, 0.9f - 0.1f * (float)i);
    glVertex2f(10.5f + 22.0f * (float)i, y);
  }
  glEnd();
}

static void draw_point_size_clamp(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glPointParameterf(GL_POINT_SIZE_MIN, 4.0f);
  row(8.5f, 1.0f); /* raised to 4 */
  glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
  row(26.5f, 15.0f); /* lowered to 9 */
  glPointParameterf(GL_POINT_SIZE_MAX, 0.5f);
  glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
  row(46.5f, 6.0f); /* lowered to 0.5, drawn 1 pixel wide */
  glPointParameterf(GL_POINT_SIZE_MAX, 100.0f);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 20.0f);
  row(64.5f, 5.0f); /* below the threshold, drawn at its own size */
  static const GLint constant[3] = {16, 0, 0};
  glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, constant);
  glPointParameteri(GL_POINT_SIZE_MIN, 3);
  row(84.5f, 2.0f); /* attenuated to 0.5, raised to 3 */
}

/* --- points_lines_state ------------------------------------------------------------------ */
/* Point size, line width and stipple compiled into a display list and restored by
 * glPopAttrib(POINT_BIT | LINE_BIT) and (ENABLE_BIT) (§5.4, §6.1.14). */
static void draw_points_lines_state(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glNewList(1, GL_COMPILE);
  glPointSize(5.0f);
  glLineWidth(3.0f);
  glLineStipple(2, 0x33ff);
  glEnable(GL_LINE_STIPPLE);
  glEndList();
  glPushAttrib(GL_POINT_BIT | GL_LINE_BIT);
  glCallList(1);
  segment(GL_LINES, 4.5f, 10.5f, 120.5f, 10.5f);
  glBegin(GL_POINTS);
  glVertex2f(20.5f, 30.5f);
  glEnd();
  glPopAttrib(); /* width 1, size 1, stipple off again */
  segment(GL_LINES, 4.5f, 50.5f, 120.5f, 50.5f);
  glBegin(GL_POINTS);
  glVertex2f(40.5f, 30.5f);
  glEnd();
  glPushAttrib(GL_ENABLE_BIT);
  glCallList(1);
  glPopAttrib(); /* stipple off, but width 3, size 5 and the pattern stay */
  segment(GL_LINES, 4.5f, 70.5f, 120.5f, 70.5f);
  glEnable(GL_LINE_STIPPLE);
  segment(GL_LINES, 4.5f, 85.5f, 120.5f, 85.5f);
  glBegin(GL_POINTS);
  glVertex2f(60.5f, 30.5f);
  glEnd();
}

/* --- antialiased points and lines (§3.3, §3.4.2) ----------------------------------------- */
/* Smooth primitives blend as applications draw them: alpha times coverage over the frame. */
static void smooth_blend(void) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void flat_segment(float x0, float y0, float x1, float y1) {
  glBegin(GL_LINES);
  glVertex2f(x0, y0);
  glVertex2f(x1, y1);
  glEnd();
}

/* --- line_smooth_widths ------------------------------------------------------------------ */
/* Widths 1, 1.5, 2, 3, 4.5 and 7 on segments at 0, 90, 27, 45 and 72 degrees whose ends sit on
 * pixel centres, corners and in between; each segment has one colour (§3.4.2). */
static void draw_line_smooth_widths(void) {
  static const float widths[] = {1.0f, 1.5f, 2.0f, 3.0f, 4.5f, 7.0f};
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_SMOOTH);
  smooth_blend();
  for (int i = 0; i < 6; ++i) {
    const float x = 8.0f + 40.0f * (float)i, f = 0.25f * (float)(i % 4);
    glLineWidth(widths[i]);
    glColor4f(1.0f, 0.9f, 0.3f, 1.0f);
    flat_segment(x + f, 10.5f, x + 28.0f, 10.5f + f); /* flat */
    glColor4f(0.4f, 1.0f, 0.7f, 1.0f);
    flat_segment(x + 2.5f + f, 24.0f, x + 2.5f, 60.0f); /* vertical */
    glColor4f(1.0f, 0.5f, 0.9f, 0.8f);
    flat_segment(x + 8.0f, 24.0f + f, x + 30.0f, 35.3f); /* 27 degrees */
    glColor4f(0.6f, 0.8f, 1.0f, 1.0f);
    flat_segment(x + 30.0f, 40.0f, x + 10.0f + f, 60.0f); /* 45 degrees, backwards */
    glColor4f(1.0f, 1.0f, 1.0f, 0.6f);
    flat_segment(x + 4.2f, 66.0f, x + 14.0f + f, 96.0f); /* 72 degrees */
  }
}

/* --- line_smooth_colors ----------------------------------------------------------------- */
/* Long smooth segments whose colour and alpha run from end to end, widths 1, 2.5 and 4, and a
 * smooth line strip: the data follow t of equation 3.6 along the segment (§3.4.2). */
static void draw_line_smooth_colors(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_SMOOTH);
  smooth_blend();
  for (int i = 0; i < 3; ++i) {
    const float y = 12.0f + 30.0f * (float)i;
    glLineWidth(i == 0 ? 1.0f : i == 1 ? 2.5f : 4.0f);
    glBegin(GL_LINES);
    glColor4f(1.0f, 0.1f, 0.2f, 1.0f);
    glVertex2f(6.0f, y);
    glColor4f(0.2f, 1.0f, 0.9f, 0.4f);
    glVertex2f(122.0f, y + 20.3f);
    glColor4f(0.9f, 0.9f, 0.1f, 0.5f);
    glVertex2f(124.0f + 40.0f * (float)i, 4.0f);
    glColor4f(0.1f, 0.3f, 1.0f, 1.0f);
    glVertex2f(150.0f + 40.0f * (float)i, 120.0f);
    glEnd();
  }
  glLineWidth(1.5f);
  glBegin(GL_LINE_STRIP);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glVertex2f(10.0f, 110.0f);
  glColor4f(1.0f, 0.3f, 0.0f, 0.7f);
  glVertex2f(90.0f, 122.0f);
  glColor4f(0.0f, 1.0f, 0.3f, 1.0f);
  glVertex2f(120.0f, 100.0f);
  glEnd();
}

/* --- line_smooth_short ------------------------------------------------------------------ */
/* Smooth segments shorter than a pixel, widths 1 and 3, along the axes and slanted: the
 * rectangle is that short, and its area in each pixel square is the coverage (§3.4.2). */
static void draw_line_smooth_short(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_SMOOTH);
  smooth_blend();
  glColor4f(1.0f, 0.9f, 0.3f, 1.0f);
  for (int i = 0; i < 8; ++i) {
    const float x = 6.5f + 7.0f * (float)i, d = 0.1f + 0.1f * (float)i;
    glLineWidth(1.0f);
    flat_segment(x, 8.0f, x, 8.0f + d);
    flat_segment(x - 0.3f, 20.5f, x - 0.3f + d, 20.5f);
    flat_segment(x, 30.2f, x + 0.7f * d, 30.2f + 0.7f * d);
    glLineWidth(3.0f);
    flat_segment(x, 44.0f, x + d, 44.25f);
  }
}

/* --- line_smooth_stipple ----------------------------------------------------------------- */
/* Stippled smooth lines along the axes, widths 1 and 3, factors 1 and 2, strips whose counter
 * runs on, and a slanted one (§3.4.2: each 1-pixel rectangle is kept or dropped by the
 * pattern). */
static void draw_line_smooth_stipple(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_LINE_STIPPLE);
  smooth_blend();
  glColor4f(1.0f, 0.9f, 0.4f, 1.0f);
  for (int i = 0; i < 2; ++i) {
    glLineWidth(i == 0 ? 1.0f : 3.0f);
    glLineStipple(1 + i, 0x3f0f);
    const float y = 10.0f + 50.0f * (float)i;
    flat_segment(4.0f, y, 120.0f, y);
    flat_segment(4.5f, y + 10.5f, 120.25f, y + 10.5f);
    flat_segment(124.5f - 100.0f * (float)i, 6.0f, 124.5f - 100.0f * (float)i, 100.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(10.0f, y + 24.0f);
    glVertex2f(50.0f, y + 24.0f);
    glVertex2f(50.0f, y + 40.0f);
    glVertex2f(110.0f, y + 40.0f);
    glEnd();
  }
  /* Slanted: the rectangles are 1 pixel long along the segment, not along the major axis. */
  glLineWidth(2.0f);
  glLineStipple(1, 0x0f0f);
  flat_segment(6.0f, 106.0f, 118.0f, 124.0f);
}

/* --- line_smooth_depth ------------------------------------------------------------------- */
/* Smooth lines through a depth-tested quad that hides the far half of each (§3.4.2, §4.1.6):
 * depth comes from t of equation 3.6 like colour. */
static void draw_line_smooth_depth(void) {
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.3f, 0.6f, 0.3f);
  glBegin(GL_QUADS);
  glVertex3f(32.0f, 16.0f, 0.0f);
  glVertex3f(96.0f, 16.0f, 0.0f);
  glVertex3f(96.0f, 112.0f, 0.0f);
  glVertex3f(32.0f, 112.0f, 0.0f);
  glEnd();
  glEnable(GL_LINE_SMOOTH);
  smooth_blend();
  /* Each segment meets the quad's depth at its midpoint, x = 64, a pixel edge. */
  for (int i = 0; i < 6; ++i) {
    glLineWidth(1.0f + (float)i);
    glColor4f(1.0f, 0.8f - 0.1f * (float)i, 0.3f, 1.0f);
    const float y = 20.0f + 16.0f * (float)i;
    glBegin(GL_LINES);
    glVertex3f(8.0f, y, -0.75f);
    glVertex3f(120.0f, y + 6.0f, 0.75f);
    glEnd();
  }
}

/* --- point_smooth_sizes ------------------------------------------------------------------ */
/* Smooth point sizes 1-10 and 1.5, 2.5, 3.7, 6.3, 14, 20 at centres, corners and in between:
 * each fragment's coverage is the area of the disc within its square (§3.3). */
static void draw_point_smooth_sizes(void) {
  static const float sizes[] = {1.0f, 2.0f,  3.0f, 4.0f, 5.0f, 6.0f, 7.0f,  8.0f,
                                9.0f, 10.0f, 1.5f, 2.5f, 3.7f, 6.3f, 14.0f, 20.0f};
  window_frame();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POINT_SMOOTH);
  smooth_blend();
  for (int i = 0; i < 16; ++i) {
    const float x = 12.0f + 24.0f * (float)(i % 8), y = 16.0f + 32.0f * (float)(i / 8);
    const float f = 0.25f * (float)(i % 3);
    glPointSize(sizes[i]);
    glBegin(GL_POINTS);
    glColor4f(1.0f, 0.9f, 0.4f, 1.0f);
    glVertex2f(x + f, y + f);
    glColor4f(0.5f, 1.0f, 0.8f, 0.6f);
    glVertex2f(x + 0.5f, y + 16.5f);
    glEnd();
  }
}

#define SCENE(nm, w, h, fn, desc)                                                                \
  {                                                                                              \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA, .draw = fn, \
    .clear = SCENE_BG                                                                            \
  }

const scene points_lines_scenes[] = {
    SCENE("line_widths", 256, 128, draw_line_widths,
          "Aliased line widths 1-7 and fractional 0.4, 1.5, 2.5, 3.49 (rounded, at least 1) on "
          "flat, vertical, steep and backward segments: w fragments per column or row (§3.4.2)."),
    SCENE("line_wide_strips", 256, 128, draw_line_wide_strips,
          "Wide line strips and loops at widths 3 and 6, each segment by the wide-line rule "
          "(§3.4.2)."),
    SCENE("line_stipple_patterns", 128, 128, draw_line_stipple_patterns,
          "glLineStipple patterns with factors 1, 2, 3, 7, 256 and 0 / 300 clamped to [1, 256] "
          "on horizontal, vertical and diagonal segments both ways (§3.4.2)."),
    SCENE("line_stipple_reset", 128, 128, draw_line_stipple_reset,
          "The stipple counter restarts per GL_LINES segment and per glBegin, and runs on "
          "through strips and a loop's closing segment (§3.4.2)."),
    SCENE("line_stipple_wide", 256, 128, draw_line_stipple_wide,
          "Stippled wide lines: each column or row of w fragments takes the stipple bit of its "
          "width-one fragment (§3.4.2)."),
    SCENE("point_sizes", 164, 72, draw_point_sizes,
          "Aliased point sizes 1-8, 0.3, 1.5, 2.5, 3.49 and 40 at centres, corners and between: "
          "squares of the rounded size, odd ones centred on a pixel, even on a corner (§3.3)."),
    SCENE("point_attenuation", 128, 128, draw_point_attenuation,
          "GL_POINT_DISTANCE_ATTENUATION constant, linear, quadratic and mixed at eye distances "
          "1.5-19.5 on the view axis (§3.3)."),
    {.name = "point_attenuation_off_axis",
     .description = "Distance attenuation of points off the view axis: d is the eye distance "
                    "(§3.3). Mesa's reference draws the sizes the specification derives.",
     .width = 128,
     .height = 128,
     .format = OSMESA_RGBA,
     .draw = draw_point_attenuation_off_axis,
     .reference_draw = reference_point_attenuation_off_axis,
     .deviation = "Mesa attenuates by |z_eye| rather than the eye distance of §3.3.",
     .clear = SCENE_BG},
    SCENE("point_size_clamp", 128, 128, draw_point_size_clamp,
          "GL_POINT_SIZE_MIN / MAX clamp the derived size (below 1 one pixel is drawn); the "
          "fade threshold has no effect without multisampling (§3.3)."),
    SCENE("points_lines_state", 128, 128, draw_points_lines_state,
          "Point size, line width and stipple in a display list, restored by glPopAttrib of "
          "POINT_BIT | LINE_BIT and of ENABLE_BIT (§5.4, §6.1.14)."),
    SCENE("line_smooth_widths", 256, 128, draw_line_smooth_widths,
          "Antialiased lines of widths 1-7 at five angles, blended: the coverage of the "
          "width-wide rectangle times alpha (§3.4.2, §3.11)."),
    SCENE("line_smooth_colors", 256, 128, draw_line_smooth_colors,
          "Long antialiased segments and a strip whose colour and alpha vary end to end, widths "
          "1-4: data interpolated by t of equation 3.6 (§3.4.2)."),
    {.name = "line_smooth_short",
     .description = "Antialiased segments 0.1-0.8 pixels long, widths 1 and 3: the coverage is "
                    "the area of the short rectangle in each pixel square (§3.4.2).",
     .width = 64,
     .height = 64,
     .format = OSMESA_RGBA,
     .draw = draw_line_smooth_short,
     .deviation =
         "Mesa 22.3's aaline stage scales the along-line coverage of segments shorter "
         "than a pixel to a tent L (1 - |s| / (L / 2 + 1/2)) around their midpoint; the "
         "rectangle's area in the pixel square is L wherever the square holds it whole "
         "(a vertical 0.6-pixel segment through a pixel: alpha 153 by §3.4.2, 115 on Mesa).",
     .clear = SCENE_BG},
    SCENE("line_smooth_stipple", 128, 128, draw_line_smooth_stipple,
          "Stippled antialiased lines of widths 1-3, axial and slanted: the pattern keeps or "
          "drops each 1-pixel rectangle, the counter runs on through a strip (§3.4.2)."),
    {.name = "line_smooth_depth",
     .description = "Antialiased lines of widths 1-6 half hidden by a depth-tested quad: depth "
                    "interpolated along the segment (§3.4.2, §4.1.6).",
     .width = 128,
     .height = 128,
     .format = OSMESA_RGBA,
     .depth_bits = 24,
     .draw = draw_line_smooth_depth,
     .clear = SCENE_BG},
    {.name = "point_smooth_sizes",
     .description = "Antialiased point sizes 1-10, 1.5-20 at centres, corners and between, "
                    "blended: coverage is the disc's area within each pixel square (§3.3).",
     .width = 200,
     .height = 72,
     .format = OSMESA_RGBA,
     .draw = draw_point_smooth_sizes,
     .deviation = "Mesa 22.3's aapoint fragment code selects its coverage ramp the wrong way "
                  "round: (1 - d^2) / (1 - k) where d^2 <= k (above 1 inside the inner radius: a "
                  "size-4 point of alpha 0.5 writes alpha 149 at its centre) and 1 in the outer "
                  "ring, so its points are hard discs over the centres within max(size / 2, 1). "
                  "§3.3 takes the disc's area in each pixel square as the coverage, in [0, 1] "
                  "(§3.2).",
     .clear = SCENE_BG},
};
const int points_lines_scene_count = sizeof points_lines_scenes / sizeof points_lines_scenes[0];
