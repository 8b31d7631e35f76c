/* glx.multisample-vs-mesa: draws a few scenes into a 4-sample double-buffered window
 * (GLX_SAMPLE_BUFFERS 1, GLX_SAMPLES 4) and writes them side by side as one binary PPM, each as X
 * shows it after glXSwapBuffers (the resolve at presentation; Mesa's glReadPixels of a
 * multisampled window returns unresolved pixels, so it is not compared). Built twice: against the
 * system's libGL (Mesa's llvmpipe) and against utahgl's drop-in libGL; compare_multisample.py
 * compares the two images scene by scene.
 *
 *   multisample-draw <out.ppm>
 */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { S = 96, SCENES = 8 };

static unsigned char g_image[S * SCENES * S * 3];

static void store_tile(int tile, const unsigned char *rgba_bottom_up) {
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x)
      for (int c = 0; c < 3; ++c)
        g_image[((S - 1 - y) * S * SCENES + tile * S + x) * 3 + c] =
            rgba_bottom_up[(y * S + x) * 4 + c];
}

static int channel(unsigned long pixel, unsigned long mask) {
  int shift = 0;
  if (!mask) return 0;
  while (!((mask >> shift) & 1)) ++shift;
  return (int)((pixel & mask) >> shift);
}

static void shown_tile(Display *dpy, Window win, int tile) {
  static unsigned char rgba[S * S * 4];
  XImage *img = XGetImage(dpy, win, 0, 0, S, S, AllPlanes, ZPixmap);
  if (!img) return;
  for (int y = 0; y < S; ++y)
    for (int x = 0; x < S; ++x) {
      unsigned long px = XGetPixel(img, x, S - 1 - y);
      unsigned char *p = rgba + (y * S + x) * 4;
      p[0] = (unsigned char)channel(px, img->red_mask);
      p[1] = (unsigned char)channel(px, img->green_mask);
      p[2] = (unsigned char)channel(px, img->blue_mask);
    }
  XDestroyImage(img);
  store_tile(tile, rgba);
}

static void start(void) {
  glViewport(0, 0, S, S);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, S, 0, S, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

/* Thin flat triangles at many angles: edge coverage. */
static void fan(void) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 24; ++i) {
    const double a0 = i * 2 * M_PI / 24, a1 = a0 + 0.11;
    glColor3f((i % 3) == 0, (i % 3) == 1, (i % 3) == 2 ? 1.0f : 0.5f);
    glVertex2d(48.3, 47.7);
    glVertex2d(48.3 + 45 * cos(a0), 47.7 + 45 * sin(a0));
    glVertex2d(48.3 + 45 * cos(a1), 47.7 + 45 * sin(a1));
  }
  glEnd();
}

static void scene(int k) {
  start();
  switch (k) {
    case 0: fan(); break;
    case 1: /* smooth shading and depth: two triangles crossing */
      glEnable(GL_DEPTH_TEST);
      glBegin(GL_TRIANGLES);
      glColor3f(1, 0, 0);
      glVertex3f(5, 10, -0.5f);
      glColor3f(0, 1, 0);
      glVertex3f(90, 30, 0.5f);
      glColor3f(0, 0, 1);
      glVertex3f(30, 88, 0.5f);
      glColor3f(1, 1, 0);
      glVertex3f(10, 80, 0.3f);
      glColor3f(1, 1, 1);
      glVertex3f(85, 85, -0.6f);
      glColor3f(0, 1, 1);
      glVertex3f(60, 4, 0.0f);
      glEnd();
      glDisable(GL_DEPTH_TEST);
      break;
    case 2: /* MULTISAMPLE off: single-sample rules, the result in every sample */
      glDisable(GL_MULTISAMPLE);
      fan();
      glEnable(GL_MULTISAMPLE);
      break;
    case 3: /* SAMPLE_COVERAGE, plain and inverted */
      glEnable(GL_SAMPLE_COVERAGE);
      glSampleCoverage(0.5f, GL_FALSE);
      glColor3f(1, 1, 1);
      glRectf(8, 8, 56, 56);
      glSampleCoverage(0.5f, GL_TRUE);
      glColor3f(1, 0.5f, 0);
      glRectf(40, 40, 88, 88);
      glSampleCoverage(0.75f, GL_FALSE);
      glColor3f(0, 1, 0.5f);
      glRectf(60, 8, 90, 30);
      glDisable(GL_SAMPLE_COVERAGE);
      break;
    case 4: /* SAMPLE_ALPHA_TO_COVERAGE, with and without SAMPLE_ALPHA_TO_ONE */
      glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
      for (int i = 0; i < 5; ++i) {
        glColor4f(1, 1, 1, 0.1f + 0.2f * i);
        glRectf(4 + 18 * i, 50, 20 + 18 * i, 90);
      }
      glEnable(GL_SAMPLE_ALPHA_TO_ONE);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      for (int i = 0; i < 5; ++i) {
        glColor4f(1, 0.5f, 0, 0.1f + 0.2f * i);
        glRectf(4 + 18 * i, 6, 20 + 18 * i, 46);
      }
      glDisable(GL_BLEND);
      glDisable(GL_SAMPLE_ALPHA_TO_ONE);
      glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
      break;
    case 5: /* per-sample stencil: a slanted triangle marks the stencil, a quad shows it */
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_ALWAYS, 1, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      glColorMask(0, 0, 0, 0);
      glBegin(GL_TRIANGLES);
      glVertex2f(10, 12);
      glVertex2f(88, 30);
      glVertex2f(35, 85);
      glEnd();
      glColorMask(1, 1, 1, 1);
      glStencilFunc(GL_EQUAL, 1, 0xff);
      glColor3f(0.2f, 1, 0.4f);
      glRectf(0, 0, S, S);
      glDisable(GL_STENCIL_TEST);
      break;
    case 6: { /* bitmaps and pixel rectangles at integral positions */
      static const unsigned char bits[8] = {0x18, 0x3c, 0x7e, 0xff, 0xff, 0x7e, 0x3c, 0x18};
      static unsigned char pixels[16 * 16 * 4];
      for (int i = 0; i < 16 * 16; ++i) {
        pixels[i * 4] = (unsigned char)(i * 7);
        pixels[i * 4 + 1] = (unsigned char)(255 - i);
        pixels[i * 4 + 2] = 90;
        pixels[i * 4 + 3] = 255;
      }
      glColor3f(1, 1, 0);
      glRasterPos2i(10, 10);
      for (int i = 0; i < 6; ++i) glBitmap(8, 8, 0, 0, 12, 3, bits);
      glRasterPos2i(40, 50);
      glPixelZoom(2, 2);
      glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
      glPixelZoom(1, 1);
      glRasterPos2i(5, 60);
      glCopyPixels(40, 50, 32, 32, GL_COLOR);
      break;
    }
    case 7: /* lines and points */
      glColor3f(1, 1, 1);
      for (int w = 1; w <= 3; w += 2) {
        glLineWidth((float)w);
        glBegin(GL_LINES);
        for (int i = 0; i < 6; ++i) {
          const double a = i * M_PI / 6 + 0.05;
          glVertex2d(24 + 44 * (w == 3), 48);
          glVertex2d(24 + 44 * (w == 3) + 20 * cos(a), 48 + 40 * sin(a));
        }
        glEnd();
      }
      glLineWidth(1);
      glColor3f(1, 0.6f, 0.2f);
      for (int s = 1; s <= 7; s += 3) {
        glPointSize((float)s);
        glBegin(GL_POINTS);
        glVertex2f(15.0f + 10 * s, 20.3f);
        glVertex2f(15.3f + 10 * s, 9.6f);
        glEnd();
      }
      glPointSize(1);
      break;
  }
}

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s <out.ppm>\n", argv[0]);
    return 1;
  }
  Display *dpy = XOpenDisplay(NULL);
  if (!dpy) return 1;
  const int attribs[] = {GLX_RENDER_TYPE,
                         GLX_RGBA_BIT,
                         GLX_DOUBLEBUFFER,
                         True,
                         GLX_RED_SIZE,
                         8,
                         GLX_GREEN_SIZE,
                         8,
                         GLX_BLUE_SIZE,
                         8,
                         GLX_DEPTH_SIZE,
                         24,
                         GLX_STENCIL_SIZE,
                         8,
                         GLX_SAMPLE_BUFFERS,
                         1,
                         GLX_SAMPLES,
                         4,
                         None};
  int n = 0;
  GLXFBConfig *configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
  if (!configs || n == 0) {
    fprintf(stderr, "no 4-sample configuration\n");
    return 1;
  }
  XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, configs[0]);
  XSetWindowAttributes swa;
  memset(&swa, 0, sizeof swa);
  swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
  Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, S, S, 0, vi->depth,
                             InputOutput, vi->visual, CWColormap, &swa);
  XMapWindow(dpy, win);
  XSync(dpy, False);
  GLXContext ctx = glXCreateNewContext(dpy, configs[0], GLX_RGBA_TYPE, NULL, True);
  if (!ctx || !glXMakeCurrent(dpy, win, ctx)) return 1;
  GLint buffers = 0, samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
  glGetIntegerv(GL_SAMPLES, &samples);
  if (buffers != 1 || samples != 4) {
    fprintf(stderr, "SAMPLE_BUFFERS %d, SAMPLES %d\n", buffers, samples);
    return 1;
  }
  for (int k = 0; k < SCENES; ++k) {
    scene(k);
    glXSwapBuffers(dpy, win);
    glFinish();
    XSync(dpy, False);
    shown_tile(dpy, win, k);
  }
  FILE *f = fopen(argv[1], "wb");
  if (!f) return 1;
  fprintf(f, "P6\n%d %d\n255\n", S * SCENES, S);
  fwrite(g_image, 1, sizeof g_image, f);
  printf("%s\n", (const char *)glGetString(GL_RENDERER));
  glXMakeCurrent(dpy, None, NULL);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  XCloseDisplay(dpy);
  return fclose(f) != 0;
}
