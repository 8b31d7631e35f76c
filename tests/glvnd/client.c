/* An ordinary GLX program, built against the system's headers and linked either
 * with glvnd's libGL.so.1 or with glvnd's split libGLX.so.0 + libOpenGL.so.0.
 * Every GL function past 1.1 and every GLX extension function comes from
 * glXGetProcAddress, as programs with a loader get them.
 *
 *   client scene OUT.ppm   a lit sphere, a VBO quad blended over it and pixels at a
 *                          window position, in a window: writes the back buffer as
 *                          PPM, prints GL_RENDERER
 *   client procs           GL 1.2-1.5 and GLX extension functions are callable and
 *                          do what they say
 *   client threads         four threads, a context and a pbuffer each, drawing at once
 *   client bad-input       bad configs, contexts and drawables, a screen without
 *                          utahgl configurations, a null display: errors, no crash,
 *                          and the context current before still draws
 */
#define GL_GLEXT_PROTOTYPES
#define GLX_GLXEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <GL/glxext.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 96, H = 96, THREADS = 4, FRAMES = 30 };

static void fail(const char *what) {
  fprintf(stderr, "FAIL: %s\n", what);
  exit(1);
}
static void check(int ok, const char *what) {
  if (!ok) fail(what);
}

static void *proc(const char *name) {
  void *p = (void *)glXGetProcAddress((const GLubyte *)name);
  if (!p) {
    fprintf(stderr, "FAIL: glXGetProcAddress(\"%s\") is NULL\n", name);
    exit(1);
  }
  return p;
}
/* The prototypes give the types only: the functions are taken by name. */
#define PROC(name) __typeof__(&name) name##_ = (__typeof__(&name))proc(#name)

static int g_errors;
static unsigned char g_last_error;
static int on_error(Display *dpy, XErrorEvent *e) {
  (void)dpy;
  ++g_errors;
  g_last_error = e->error_code;
  return 0;
}

static GLXFBConfig choose(Display *dpy, int screen, int drawable_bit) {
  const int attribs[] = {GLX_DRAWABLE_TYPE,
                         drawable_bit,
                         GLX_RENDER_TYPE,
                         GLX_RGBA_BIT,
                         GLX_DOUBLEBUFFER,
                         True,
                         GLX_RED_SIZE,
                         8,
                         GLX_DEPTH_SIZE,
                         16,
                         None};
  int n = 0;
  GLXFBConfig *configs = glXChooseFBConfig(dpy, screen, attribs, &n);
  check(configs && n > 0, "glXChooseFBConfig found no configuration");
  GLXFBConfig c = configs[0];
  XFree(configs);
  return c;
}

static Window make_window(Display *dpy, GLXFBConfig config) {
  XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, config);
  check(vi != NULL, "glXGetVisualFromFBConfig");
  XSetWindowAttributes a;
  memset(&a, 0, sizeof a);
  a.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
  Window w = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput,
                           vi->visual, CWColormap, &a);
  XFree(vi);
  XMapWindow(dpy, w);
  XSync(dpy, False);
  return w;
}

static GLXPbuffer make_pbuffer(Display *dpy, GLXFBConfig config) {
  const int attribs[] = {GLX_PBUFFER_WIDTH, W, GLX_PBUFFER_HEIGHT, H, None};
  GLXPbuffer p = glXCreatePbuffer(dpy, config, attribs);
  check(p != None, "glXCreatePbuffer");
  return p;
}

static void pixel(int x, int y, unsigned char out[3]) {
  glReadPixels(x, y, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, out);
}
static int pixel_is(int x, int y, int r, int g, int b) {
  unsigned char p[3];
  pixel(x, y, p);
  return p[0] == r && p[1] == g && p[2] == b;
}

/* The tests are of utahgl: glvnd falls back to another vendor when utahgl is not found. */
static int on_utahgl(void) {
  const char *renderer = (const char *)glGetString(GL_RENDERER);
  return renderer && strncmp(renderer, "utahgl", 6) == 0;
}

static void sphere(float r) {
  enum { SLICES = 20 };
  for (int i = 0; i < SLICES; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= SLICES; ++j) {
      for (int k = 0; k < 2; ++k) {
        const double th = M_PI * (i + k) / SLICES, ph = 2 * M_PI * j / SLICES;
        const double x = sin(th) * cos(ph), y = cos(th), z = sin(th) * sin(ph);
        glNormal3d(x, y, z);
        glVertex3d(r * x, r * y, r * z);
      }
    }
    glEnd();
  }
}

/* --- scene ------------------------------------------------------------------ */

static int scene(const char *out) {
  PROC(glXCreateContextAttribsARB);
  PROC(glGenBuffers);
  PROC(glBindBuffer);
  PROC(glBufferData);
  PROC(glBlendEquation);
  PROC(glBlendColor);
  PROC(glWindowPos2i);
  Display *dpy = XOpenDisplay(NULL);
  check(dpy != NULL, "XOpenDisplay");
  GLXFBConfig config = choose(dpy, DefaultScreen(dpy), GLX_WINDOW_BIT);
  Window win = make_window(dpy, config);
  const int attribs[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
  GLXContext ctx = glXCreateContextAttribsARB_(dpy, config, NULL, True, attribs);
  check(ctx != NULL, "glXCreateContextAttribsARB for GL 1.5");
  check(glXMakeCurrent(dpy, win, ctx), "glXMakeCurrent");
  printf("%s\n", (const char *)glGetString(GL_RENDERER));

  const GLfloat position[] = {1, 2, 2, 0}, specular[] = {1, 1, 1, 1};
  glClearColor(0, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 2, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -4);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  sphere(1.1f);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);

  /* A quad from a vertex buffer, blended with a constant colour (GL 1.4, 1.5). */
  const GLfloat quad[] = {-0.3f, -0.3f, 1.4f, -0.3f, 1.4f, 1.4f, -0.3f, 1.4f};
  GLuint vbo = 0;
  glGenBuffers_(1, &vbo);
  glBindBuffer_(GL_ARRAY_BUFFER, vbo);
  glBufferData_(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, (const void *)0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnable(GL_BLEND);
  glBlendColor_(0.5f, 0.5f, 0.5f, 0.5f);
  glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
  glBlendEquation_(GL_FUNC_ADD);
  glColor3f(0, 1, 0);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glDisable(GL_BLEND);

  /* Pixels at a window position (GL 1.4). */
  static GLubyte red[8 * 8 * 3];
  for (int i = 0; i < 8 * 8; ++i) red[3 * i] = 255;
  glWindowPos2i_(4, 4);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, red);
  glFinish();
  check(glGetError() == GL_NO_ERROR, "scene: a GL error");

  static unsigned char rgb[W * H * 3];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glXSwapBuffers(dpy, win);
  check(pixel_is(8, 8, 255, 0, 0), "scene: the pixel rectangle is not there");
  check(pixel_is(W - 2, 2, 0, 0, 51), "scene: the clear colour is not there");
  unsigned char p[3];
  pixel(W * 3 / 4, H * 3 / 4, p);
  check(p[1] > 100 && p[0] < 10, "scene: the blended quad is not there");

  FILE *f = fopen(out, "wb");
  check(f != NULL, "cannot write the image");
  fprintf(f, "P6\n%d %d\n255\n", W, H);
  for (int y = H - 1; y >= 0; --y) fwrite(rgb + y * W * 3, 3, W, f);
  fclose(f);
  glXMakeCurrent(dpy, None, NULL);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  XCloseDisplay(dpy);
  return 0;
}

/* --- procs ------------------------------------------------------------------ */

static int procs(void) {
  PROC(glXCreateContextAttribsARB);
  PROC(glXSwapIntervalEXT);
  PROC(glXSwapIntervalMESA);
  PROC(glXGetSwapIntervalMESA);
  PROC(glXSwapIntervalSGI);
  PROC(glXCreatePbuffer);
  PROC(glXMakeContextCurrent);
  PROC(glTexImage3D);        /* 1.2 */
  PROC(glDrawRangeElements); /* 1.2 */
  PROC(glActiveTexture);     /* 1.3 */
  PROC(glMultiTexCoord2f);   /* 1.3 */
  PROC(glFogCoordf);         /* 1.4 */
  PROC(glSecondaryColor3f);  /* 1.4 */
  PROC(glPointParameterf);   /* 1.4 */
  PROC(glWindowPos2i);       /* 1.4 */
  PROC(glBlendEquation);     /* 1.4 */
  PROC(glGenBuffers);        /* 1.5 */
  PROC(glIsBuffer);          /* 1.5 */
  PROC(glBindBuffer);        /* 1.5 */
  PROC(glBufferData);        /* 1.5 */
  PROC(glMapBuffer);         /* 1.5 */
  PROC(glUnmapBuffer);       /* 1.5 */
  PROC(glGenQueries);        /* 1.5 */
  PROC(glBeginQuery);        /* 1.5 */
  PROC(glEndQuery);          /* 1.5 */
  PROC(glGetQueryObjectuiv); /* 1.5 */
  PROC(glActiveTextureARB);  /* an extension alias */
  Display *dpy = XOpenDisplay(NULL);
  check(dpy != NULL, "XOpenDisplay");
  const int screen = DefaultScreen(dpy);
  const char *ext = glXQueryExtensionsString(dpy, screen);
  check(ext && strstr(ext, "GLX_EXT_swap_control"), "GLX_EXT_swap_control not listed");
  check(strstr(ext, "GLX_ARB_create_context") != NULL, "GLX_ARB_create_context not listed");

  GLXFBConfig config = choose(dpy, screen, GLX_WINDOW_BIT | GLX_PBUFFER_BIT);
  const int attribs[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
  GLXContext ctx = glXCreateContextAttribsARB_(dpy, config, NULL, True, attribs);
  check(ctx != NULL, "glXCreateContextAttribsARB");
  const int pattribs[] = {GLX_PBUFFER_WIDTH, 32, GLX_PBUFFER_HEIGHT, 32, None};
  GLXPbuffer pbuffer = glXCreatePbuffer_(dpy, config, pattribs);
  check(pbuffer != None, "glXCreatePbuffer through glXGetProcAddress");
  check(glXMakeContextCurrent_(dpy, pbuffer, pbuffer, ctx), "glXMakeContextCurrent");
  check(on_utahgl(), "procs: not rendered by utahgl");
  check(strncmp((const char *)glGetString(GL_VERSION), "1.", 2) == 0, "GL_VERSION is not 1.x");

  GLint i4[4];
  GLfloat f4[4];
  glActiveTexture_(GL_TEXTURE1);
  glGetIntegerv(GL_ACTIVE_TEXTURE, i4);
  check(i4[0] == GL_TEXTURE1, "glActiveTexture");
  glActiveTextureARB_(GL_TEXTURE0);
  glGetIntegerv(GL_ACTIVE_TEXTURE, i4);
  check(i4[0] == GL_TEXTURE0, "glActiveTextureARB");
  glMultiTexCoord2f_(GL_TEXTURE0, 0.25f, 0.75f);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f4);
  check(f4[0] == 0.25f && f4[1] == 0.75f, "glMultiTexCoord2f");
  static const GLubyte texels[2 * 2 * 2 * 4];
  glTexImage3D_(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, i4);
  check(i4[0] == 2, "glTexImage3D");
  glFogCoordf_(0.5f);
  glGetFloatv(GL_CURRENT_FOG_COORD, f4);
  check(f4[0] == 0.5f, "glFogCoordf");
  glSecondaryColor3f_(0, 1, 0);
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, f4);
  check(f4[1] == 1 && f4[0] == 0, "glSecondaryColor3f");
  glPointParameterf_(GL_POINT_SIZE_MIN, 2);
  glGetFloatv(GL_POINT_SIZE_MIN, f4);
  check(f4[0] == 2, "glPointParameterf");
  glBlendEquation_(GL_FUNC_REVERSE_SUBTRACT);
  glGetIntegerv(GL_BLEND_EQUATION, i4);
  check(i4[0] == GL_FUNC_REVERSE_SUBTRACT, "glBlendEquation");
  glBlendEquation_(GL_FUNC_ADD);
  glWindowPos2i_(3, 4);
  glGetIntegerv(GL_CURRENT_RASTER_POSITION, i4);
  check(i4[0] == 3 && i4[1] == 4, "glWindowPos2i");

  /* A vertex buffer mapped back, then drawn by index range under an occlusion query. */
  const GLfloat quad[] = {0, 0, 8, 0, 8, 8, 0, 8};
  const GLushort indices[] = {0, 1, 2, 3};
  GLuint vbo = 0, query = 0, samples = 0;
  glGenBuffers_(1, &vbo);
  glBindBuffer_(GL_ARRAY_BUFFER, vbo);
  glBufferData_(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  const GLfloat *mapped = glMapBuffer_(GL_ARRAY_BUFFER, GL_READ_ONLY);
  check(mapped && mapped[2] == 8, "glMapBuffer");
  check(glUnmapBuffer_(GL_ARRAY_BUFFER), "glUnmapBuffer");
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 32, 0, 32, -1, 1);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glVertexPointer(2, GL_FLOAT, 0, (const void *)0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glGenQueries_(1, &query);
  glBeginQuery_(GL_SAMPLES_PASSED, query);
  glColor3f(1, 1, 0);
  glDrawRangeElements_(GL_TRIANGLE_FAN, 0, 3, 4, GL_UNSIGNED_SHORT, indices);
  glEndQuery_(GL_SAMPLES_PASSED);
  glGetQueryObjectuiv_(query, GL_QUERY_RESULT, &samples);
  check(samples == 64, "the occlusion query does not count the 8x8 quad");
  check(pixel_is(4, 4, 255, 255, 0) && pixel_is(12, 12, 0, 0, 0), "the VBO quad is not drawn");
  check(glGetError() == GL_NO_ERROR, "procs: a GL error");

  /* The swap interval of a window, through all three extensions. */
  Window win = make_window(dpy, config);
  check(glXMakeContextCurrent_(dpy, win, win, ctx), "glXMakeContextCurrent to a window");
  glXSwapIntervalEXT_(dpy, win, 2);
  unsigned int interval = 0;
  glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &interval);
  check(interval == 2, "glXSwapIntervalEXT");
  check(glXSwapIntervalMESA_(0) == 0 && glXGetSwapIntervalMESA_() == 0, "glXSwapIntervalMESA");
  check(glXSwapIntervalSGI_(1) == 0 && glXGetSwapIntervalMESA_() == 1, "glXSwapIntervalSGI");
  check(glXSwapIntervalSGI_(0) == GLX_BAD_VALUE, "glXSwapIntervalSGI(0) is not GLX_BAD_VALUE");
  glXSwapIntervalMESA_(0);
  glXSwapBuffers(dpy, win);

  /* A second context on the same pbuffer keeps its own state; the first keeps its own. */
  GLXContext other = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, ctx, True);
  check(other != NULL, "a second context");
  check(glXMakeContextCurrent_(dpy, pbuffer, pbuffer, other), "the second context current");
  check(glIsBuffer_(vbo), "the share list's buffer object is not shared");
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  check(pixel_is(4, 4, 255, 0, 0), "the second context does not draw");
  check(glXMakeContextCurrent_(dpy, pbuffer, pbuffer, ctx), "the first context current again");
  glGetFloatv(GL_COLOR_CLEAR_VALUE, f4);
  check(f4[0] == 0 && f4[3] == 1 && glXGetCurrentContext() == ctx, "the first context's state");
  glXDestroyContext(dpy, other);

  /* A GL function no one implements: glvnd hands out a stub that does nothing. */
  void (*unknown)(void) = glXGetProcAddress((const GLubyte *)"glUtahglNoSuchFunction");
  if (unknown) unknown();
  check(glGetError() == GL_NO_ERROR, "procs: a GL error");

  glXMakeCurrent(dpy, None, NULL);
  check(glXSwapIntervalMESA_(1) == GLX_BAD_CONTEXT, "glXSwapIntervalMESA without a context");
  check(glXGetSwapIntervalMESA_() == 0, "glXGetSwapIntervalMESA without a context");
  glXDestroyContext(dpy, ctx);
  glXDestroyPbuffer(dpy, pbuffer);
  XDestroyWindow(dpy, win);
  XCloseDisplay(dpy);
  printf("procs: 20 GL and 7 GLX functions by name, all callable\n");
  return 0;
}

/* --- threads ---------------------------------------------------------------- */

struct worker {
  Display *dpy;
  GLXFBConfig config;
  int index;
  const char *failure;
};
static pthread_barrier_t g_barrier;

static void *work(void *arg) {
  struct worker *w = arg;
  GLXPbuffer pbuffer = make_pbuffer(w->dpy, w->config);
  GLXContext ctx = glXCreateNewContext(w->dpy, w->config, GLX_RGBA_TYPE, NULL, True);
  if (!ctx || !glXMakeContextCurrent(w->dpy, pbuffer, pbuffer, ctx)) {
    w->failure = "no context current";
    pthread_barrier_wait(&g_barrier);
    return NULL;
  }
  if (!on_utahgl()) w->failure = "not rendered by utahgl";
  pthread_barrier_wait(&g_barrier); /* every thread's context current: all draw at once */
  const int shade = 40 * (w->index + 1);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, W, 0, H, -1, 1);
  for (int frame = 0; frame < FRAMES && !w->failure; ++frame) {
    glClearColor(shade / 255.0f, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3ub(0, (GLubyte)shade, (GLubyte)frame);
    glRecti(10, 10, 10 + 5 * (w->index + 1), 20);
    if (glXGetCurrentContext() != ctx) w->failure = "glXGetCurrentContext is another's";
    if (!pixel_is(2, 2, shade, 0, 0)) w->failure = "the clear colour is another thread's";
    if (!pixel_is(10 + 5 * (w->index + 1) - 1, 15, 0, shade, frame))
      w->failure = "the rectangle is another thread's";
  }
  glXMakeContextCurrent(w->dpy, None, None, NULL);
  glXDestroyContext(w->dpy, ctx);
  glXDestroyPbuffer(w->dpy, pbuffer);
  return NULL;
}

static int threads(void) {
  check(XInitThreads(), "XInitThreads");
  Display *dpy = XOpenDisplay(NULL);
  check(dpy != NULL, "XOpenDisplay");
  GLXFBConfig config = choose(dpy, DefaultScreen(dpy), GLX_PBUFFER_BIT);
  struct worker w[THREADS];
  pthread_t t[THREADS];
  pthread_barrier_init(&g_barrier, NULL, THREADS);
  for (int i = 0; i < THREADS; ++i) {
    w[i] = (struct worker){dpy, config, i, NULL};
    check(pthread_create(&t[i], NULL, work, &w[i]) == 0, "pthread_create");
  }
  int failed = 0;
  for (int i = 0; i < THREADS; ++i) {
    pthread_join(t[i], NULL);
    if (w[i].failure) fprintf(stderr, "thread %d: %s\n", i, w[i].failure), failed = 1;
  }
  XCloseDisplay(dpy);
  check(!failed, "threads");
  printf("threads: %d threads, %d frames each, each saw its own context and pixels\n", THREADS,
         FRAMES);
  return 0;
}

/* --- bad-input -------------------------------------------------------------- */

/* `call` gives at least one X error and no crash. */
#define EXPECT_ERROR(call)                                  \
  do {                                                      \
    const int before = g_errors;                            \
    call;                                                   \
    XSync(dpy, False);                                      \
    if (g_errors == before) fail(#call " gave no X error"); \
    ++checked;                                              \
  } while (0)

static int bad_input(void) {
  PROC(glXCreateContextAttribsARB);
  PROC(glXSwapIntervalEXT);
  PROC(glXSwapIntervalMESA);
  Display *dpy = XOpenDisplay(NULL);
  check(dpy != NULL, "XOpenDisplay");
  XSetErrorHandler(on_error);
  int checked = 0;
  const int screen = DefaultScreen(dpy);
  GLXFBConfig config = choose(dpy, screen, GLX_PBUFFER_BIT);
  GLXPbuffer pbuffer = make_pbuffer(dpy, config);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
  check(ctx && glXMakeContextCurrent(dpy, pbuffer, pbuffer, ctx), "a context current");
  check(on_utahgl(), "bad-input: not rendered by utahgl");
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);

  static int not_a_handle[64];
  GLXFBConfig bad_config = (GLXFBConfig)not_a_handle;
  GLXContext bad_context = (GLXContext)not_a_handle;
  int value = 0;
  const int gl32[] = {GLX_CONTEXT_MAJOR_VERSION_ARB,
                      3,
                      GLX_CONTEXT_MINOR_VERSION_ARB,
                      2,
                      GLX_CONTEXT_PROFILE_MASK_ARB,
                      GLX_CONTEXT_CORE_PROFILE_BIT_ARB,
                      None};
  EXPECT_ERROR(check(!glXCreateNewContext(dpy, bad_config, GLX_RGBA_TYPE, NULL, True),
                     "a context from a bad FBConfig"));
  EXPECT_ERROR(check(!glXCreateContextAttribsARB_(dpy, bad_config, NULL, True, NULL),
                     "glXCreateContextAttribsARB from a bad FBConfig"));
  EXPECT_ERROR(
      check(!glXCreateContextAttribsARB_(dpy, config, NULL, True, gl32), "a GL 3.2 core context"));
  EXPECT_ERROR(check(!glXCreateContextAttribsARB_(dpy, config, bad_context, True, NULL),
                     "a context sharing with a bad context"));
  EXPECT_ERROR(check(!glXCreatePbuffer(dpy, bad_config, NULL), "a pbuffer of a bad FBConfig"));
  check(glXGetFBConfigAttrib(dpy, bad_config, GLX_RED_SIZE, &value) != Success,
        "glXGetFBConfigAttrib of a bad FBConfig succeeds");
  EXPECT_ERROR(check(!glXMakeContextCurrent(dpy, pbuffer, pbuffer, bad_context),
                     "glXMakeContextCurrent of a bad context"));
  EXPECT_ERROR(check(!glXMakeContextCurrent(dpy, 0x7ffffff, 0x7ffffff, ctx),
                     "glXMakeContextCurrent to a bad drawable"));
  EXPECT_ERROR(glXDestroyContext(dpy, bad_context));
  EXPECT_ERROR(glXSwapIntervalEXT_(dpy, 0x7ffffff, 1));
  EXPECT_ERROR(glXSwapBuffers(dpy, 0x7ffffff));
  EXPECT_ERROR(glXDestroyPbuffer(dpy, 0x7ffffff));

  /* A null display: nothing, and nothing crashes. */
  int n = 0;
  check(!glXCreateContextAttribsARB_(NULL, config, NULL, True, NULL),
        "glXCreateContextAttribsARB on a null display");
  glXSwapIntervalEXT_(NULL, pbuffer, 1);
  check(!glXGetCurrentDisplay() || glXGetCurrentDisplay() == dpy, "glXGetCurrentDisplay");

  /* A second screen utahgl has no configurations for (depth 16): nothing is offered there,
   * and utahgl's context cannot be made current to a window there. */
  int other_screens = 0;
  if (ScreenCount(dpy) > 1) {
    const int s = (screen + 1) % ScreenCount(dpy);
    GLXFBConfig *configs = glXGetFBConfigs(dpy, s, &n);
    check(n == 0 || (configs && configs[0] != config), "utahgl configurations on the screen");
    if (configs) XFree(configs);
    int rgba[] = {GLX_RGBA, None};
    XVisualInfo *vi = glXChooseVisual(dpy, s, rgba);
    check(vi == NULL, "a visual chosen on the screen");
    XVisualInfo templ;
    memset(&templ, 0, sizeof templ);
    templ.screen = s;
    vi = XGetVisualInfo(dpy, VisualScreenMask, &templ, &n);
    check(vi != NULL, "no visual on the other screen");
    EXPECT_ERROR(check(!glXCreateContext(dpy, vi, NULL, True), "a context on the screen"));
    XFree(vi);
    Window other = XCreateSimpleWindow(dpy, RootWindow(dpy, s), 0, 0, 16, 16, 0, 0, 0);
    XSync(dpy, False);
    EXPECT_ERROR(check(!glXMakeContextCurrent(dpy, other, other, ctx),
                       "utahgl's context current to another screen's window"));
    XDestroyWindow(dpy, other);
    other_screens = 1;
  }

  /* The context current before is current still and draws. */
  check(glXGetCurrentContext() == ctx, "the current context changed");
  check(pixel_is(1, 1, 0, 255, 0), "the pixels changed");
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  check(pixel_is(1, 1, 255, 0, 255), "the context no longer draws");
  check(glGetError() == GL_NO_ERROR, "bad-input: a GL error");
  check(glXSwapIntervalMESA_(0) != 0, "glXSwapIntervalMESA on a pbuffer succeeds");

  glXMakeContextCurrent(dpy, None, None, NULL);
  glXDestroyContext(dpy, ctx);
  glXDestroyPbuffer(dpy, pbuffer);
  XCloseDisplay(dpy);
  printf("bad-input: %d bad calls gave X errors%s, none crashed\n", checked,
         other_screens ? " (two on a screen without utahgl configurations)" : "");
  return 0;
}

int main(int argc, char **argv) {
  if (argc == 3 && strcmp(argv[1], "scene") == 0) return scene(argv[2]);
  if (argc == 2 && strcmp(argv[1], "procs") == 0) return procs();
  if (argc == 2 && strcmp(argv[1], "threads") == 0) return threads();
  if (argc == 2 && strcmp(argv[1], "bad-input") == 0) return bad_input();
  fprintf(stderr, "usage: %s scene OUT.ppm | procs | threads | bad-input\n", argv[0]);
  return 2;
}
