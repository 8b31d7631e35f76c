/* utahgl conformance suite: glReadPixels (§4.3.2) formats, types and pack parameters
 * (§4.3.2, table 3.1 glPixelStore). Each scene renders the same frame; its readback() reads
 * it back and turns what it read into the RGBA8 output image. Unless stated otherwise the
 * left half of the image comes from a GL_UNSIGNED_BYTE read, the right half from GL_FLOAT. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"
#include "shapes.h"

static void draw_readback_frame(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  sc_camera(3.2);
  /* Unlit strip with alpha from 0 to 1 behind, then a lit torus with material alpha 0.7. */
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 8; ++i) {
    float x = -1.4f + 2.8f * (float)i / 8.0f, t = (float)i / 8.0f;
    glColor4f(0.9f, 0.3f + 0.6f * t, 0.2f, t);
    glVertex3f(x, -1.05f, -0.5f);
    glColor4f(0.2f, 0.4f, 0.9f - 0.5f * t, 1.0f - t);
    glVertex3f(x, -0.45f, -0.5f);
  }
  glEnd();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glPushMatrix();
  glLoadIdentity();
  sc_light4(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
  glPopMatrix();
  sc_mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  glColor4f(0.55f, 0.3f, 0.15f, 0.7f);
  glTranslatef(0.1f, 0.25f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
  shape_torus(0.85f, 0.32f, 40, 16, 0);
}

static unsigned char f2b(float f) {
  float v = f < 0.0f ? 0.0f : f > 1.0f ? 1.0f : f;
  return (unsigned char)lrintf(v * 255.0f);
}

static void put(unsigned char *o, unsigned char r, unsigned char g, unsigned char b,
                unsigned char a) {
  o[0] = r;
  o[1] = g;
  o[2] = b;
  o[3] = a;
}

/* Reads the whole frame as `format` twice (ubyte and float) and writes components into the
 * output: RGBA and RGB as colours, LUMINANCE and ALPHA as grey. */
static void read_colour(GLenum format, int ncomp, unsigned char *rgba, int w, int h) {
  unsigned char *ub = malloc((size_t)w * h * ncomp);
  float *fl = malloc((size_t)w * h * ncomp * sizeof(float));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, GL_UNSIGNED_BYTE, ub);
  glReadPixels(0, 0, w, h, format, GL_FLOAT, fl);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      size_t i = (size_t)y * w + x;
      unsigned char c[4];
      for (int k = 0; k < ncomp; ++k) {
        c[k] = x < w / 2 ? ub[i * ncomp + k] : f2b(fl[i * ncomp + k]);
      }
      unsigned char *o = rgba + i * 4;
      if (ncomp == 1) {
        put(o, c[0], c[0], c[0], 255);
      } else {
        put(o, c[0], c[1], c[2], ncomp == 4 ? c[3] : 255);
      }
    }
  }
  free(ub);
  free(fl);
}

static void readback_rgba(unsigned char *rgba, int w, int h) {
  read_colour(GL_RGBA, 4, rgba, w, h);
}
static void readback_rgb(unsigned char *rgba, int w, int h) { read_colour(GL_RGB, 3, rgba, w, h); }
static void readback_luminance(unsigned char *rgba, int w, int h) {
  read_colour(GL_LUMINANCE, 1, rgba, w, h);
}
static void readback_alpha(unsigned char *rgba, int w, int h) {
  read_colour(GL_ALPHA, 1, rgba, w, h);
}

/* Depth: ubyte as grey on the left; float on the right, stretched from [0.55, 0.8] to
 * [0.1, 1] so that the object's depth range fills the grey scale. */
static void readback_depth(unsigned char *rgba, int w, int h) {
  unsigned char *ub = malloc((size_t)w * h);
  float *fl = malloc((size_t)w * h * sizeof(float));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, ub);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, fl);
  for (int i = 0; i < w * h; ++i) {
    unsigned char v = (i % w) < w / 2 ? ub[i] : f2b((fl[i] - 0.55f) * 4.0f);
    put(rgba + (size_t)i * 4, v, v, v, 255);
  }
  free(ub);
  free(fl);
}

#define SENTINEL 0xA7

/* GL_PACK_ALIGNMENT 1, 2, 4 and 8 for four horizontal bands read as GL_RGB ubyte of an odd
 * width; a band whose padding bytes were written is painted magenta. */
static void readback_alignment(unsigned char *rgba, int w, int h) {
  static const int aligns[4] = {1, 2, 4, 8};
  int band = h / 4;
  for (int b = 0; b < 4; ++b) {
    int a = aligns[b], y0 = b * band, rows = b == 3 ? h - y0 : band;
    size_t stride = ((size_t)w * 3 + (size_t)a - 1) / (size_t)a * (size_t)a;
    unsigned char *buf = malloc(stride * rows + 64);
    memset(buf, SENTINEL, stride * rows + 64);
    glPixelStorei(GL_PACK_ALIGNMENT, a);
    glReadPixels(0, y0, w, rows, GL_RGB, GL_UNSIGNED_BYTE, buf);
    int bad = 0;
    for (int y = 0; y < rows; ++y) {
      for (size_t p = (size_t)w * 3; p < stride; ++p) bad |= buf[y * stride + p] != SENTINEL;
    }
    for (size_t p = stride * rows; p < stride * rows + 64; ++p) bad |= buf[p] != SENTINEL;
    for (int y = 0; y < rows; ++y) {
      for (int x = 0; x < w; ++x) {
        const unsigned char *s = buf + y * stride + (size_t)x * 3;
        unsigned char *o = rgba + ((size_t)(y0 + y) * w + x) * 4;
        if (bad) {
          put(o, 255, 0, 255, 255);
        } else {
          put(o, s[0], s[1], s[2], 255);
        }
      }
    }
    free(buf);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

/* GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS and GL_PACK_SKIP_ROWS: the frame is read as four
 * GL_RGBA tiles into one larger client image, each tile at its place plus a margin, the left
 * tiles as ubyte and the right ones as float. Writes outside the tiles paint the output's
 * bottom row magenta. */
static void readback_row_skip(unsigned char *rgba, int w, int h) {
  const int mx = 5, my = 3, big_w = w + mx + 9, big_h = h + my + 4;
  unsigned char *ub = malloc((size_t)big_w * big_h * 4);
  float *fl = malloc((size_t)big_w * big_h * 4 * sizeof(float));
  memset(ub, SENTINEL, (size_t)big_w * big_h * 4);
  for (size_t i = 0; i < (size_t)big_w * big_h * 4; ++i) fl[i] = -7.0f;
  glPixelStorei(GL_PACK_ROW_LENGTH, big_w);
  int tw = w / 2, th = h / 2;
  for (int t = 0; t < 4; ++t) {
    int tx = (t % 2) * tw, ty = (t / 2) * th;
    int cw = t % 2 ? w - tw : tw, ch = t / 2 ? h - th : th;
    glPixelStorei(GL_PACK_SKIP_PIXELS, tx + mx);
    glPixelStorei(GL_PACK_SKIP_ROWS, ty + my);
    if (t % 2) {
      glReadPixels(tx, ty, cw, ch, GL_RGBA, GL_FLOAT, fl);
    } else {
      glReadPixels(tx, ty, cw, ch, GL_RGBA, GL_UNSIGNED_BYTE, ub);
    }
  }
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  int bad = 0;
  for (int y = 0; y < big_h; ++y) {
    for (int x = 0; x < big_w; ++x) {
      size_t i = ((size_t)y * big_w + x) * 4;
      int inside = x >= mx && x < mx + w && y >= my && y < my + h;
      int right = inside && x - mx >= tw;
      for (int k = 0; k < 4; ++k) {
        if (!inside || right) bad |= ub[i + k] != SENTINEL;
        if (!inside || !right) bad |= fl[i + k] != -7.0f;
      }
      if (!inside) continue;
      unsigned char *o = rgba + ((size_t)(y - my) * w + (x - mx)) * 4;
      if (right) {
        put(o, f2b(fl[i]), f2b(fl[i + 1]), f2b(fl[i + 2]), f2b(fl[i + 3]));
      } else {
        put(o, ub[i], ub[i + 1], ub[i + 2], ub[i + 3]);
      }
    }
  }
  if (bad) {
    for (int x = 0; x < w; ++x) put(rgba + (size_t)x * 4, 255, 0, 255, 255);
  }
  free(ub);
  free(fl);
}

#define RB(nm, w, h, fn, r, g, b, a, desc)                                            \
  {                                                                                   \
    .name = nm, .description = desc, .width = w, .height = h, .format = OSMESA_RGBA,  \
    .depth_bits = 24, .draw = draw_readback_frame, .readback = fn, .clear = SCENE_BG, \
    .readback_bg = {                                                                  \
      r,                                                                              \
      g,                                                                              \
      b,                                                                              \
      a                                                                               \
    }                                                                                 \
  }

const scene readback_scenes[] = {
    RB("readback_rgba", 128, 96, readback_rgba, 51, 51, 102, 255,
       "glReadPixels GL_RGBA as GL_UNSIGNED_BYTE (left) and GL_FLOAT (right), alpha included "
       "(§4.3.2)."),
    RB("readback_rgb", 128, 96, readback_rgb, 51, 51, 102, 255,
       "glReadPixels GL_RGB as GL_UNSIGNED_BYTE (left) and GL_FLOAT (right) (§4.3.2)."),
    RB("readback_luminance", 128, 96, readback_luminance, 204, 204, 204, 255,
       "glReadPixels GL_LUMINANCE, ubyte and float: L = R + G + B, clamped to [0, 1] "
       "(§4.3.2)."),
    RB("readback_alpha", 128, 96, readback_alpha, 255, 255, 255, 255,
       "glReadPixels GL_ALPHA, ubyte and float: the colour buffer's alpha (lit alpha is the "
       "diffuse alpha, §2.14.1) (§4.3.2)."),
    RB("readback_depth", 128, 96, readback_depth, 255, 255, 255, 255,
       "glReadPixels GL_DEPTH_COMPONENT as GL_UNSIGNED_BYTE (left) and GL_FLOAT (right, "
       "stretched) (§4.3.2)."),
    RB("readback_pack_alignment", 125, 96, readback_alignment, 51, 51, 102, 255,
       "GL_PACK_ALIGNMENT 1, 2, 4, 8 (bottom to top) for GL_RGB rows of an odd width: rows "
       "start at multiples of the alignment, padding untouched (§4.3.2)."),
    RB("readback_pack_row_skip", 128, 96, readback_row_skip, 51, 51, 102, 255,
       "GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS and GL_PACK_SKIP_ROWS place four tiles into a "
       "larger client image, nothing else written (§4.3.2)."),
};
const int readback_scene_count = sizeof readback_scenes / sizeof readback_scenes[0];
