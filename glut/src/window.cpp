// Windows: each one owns an RGBA8 buffer and the utahgl OSMesa context drawing into it.
#include <GL/gl.h>

#include <algorithm>
#include <cstring>

#include "toolkit.h"

namespace utahglut {

Window *window_by_id(int id) {
  auto &ws = toolkit().windows;
  if (id < 1 || id > static_cast<int>(ws.size())) return nullptr;
  return ws[id - 1].get();
}

void make_current(Window &w) {
  toolkit().current = &w;
  OSMesaMakeCurrent(w.context, w.pixels.data(), GL_UNSIGNED_BYTE, w.width, w.height);
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // top row first: the layout of X images and files
}

void reallocate(Window &w, int width, int height) {
  w.width = std::max(width, 1), w.height = std::max(height, 1);
  w.pixels.assign(static_cast<size_t>(w.width) * w.height * 4, 0);
  w.front = w.pixels;
  Window *previous = toolkit().current;
  make_current(w);
  if (previous && previous != &w) make_current(*previous);
  w.reshape_pending = w.redisplay = true;
}

void present(Window &w) {
  if (w.double_buffered()) {
    glFinish();
    w.front = w.pixels;
  } else if (w.mode & GLUT_MULTISAMPLE) {
    glFinish();  // the buffer shows the samples' resolution
  }
  toolkit().presenter->present(w);
}

// Modes utahgl cannot give: colour index, stereo, luminance.
static bool mode_possible(unsigned mode) {
  return !(mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE));
}

void destroy_window(Window &w) {
  Toolkit &t = toolkit();
  if (w.cb.close) {
    Window *previous = t.current;
    make_current(w);
    w.cb.close();
    if (previous && previous != &w && window_by_id(previous->id)) make_current(*previous);
  }
  t.presenter->close(w);
  if (t.current == &w) {
    t.current = nullptr;
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  t.windows[w.id - 1].reset();  // destroys the context
}

}  // namespace utahglut

using namespace utahglut;

UTAHGLUT_EXPORT int glutCreateWindow(const char *title) {
  require_init("glutCreateWindow");
  Toolkit &t = toolkit();
  if (!mode_possible(t.init_mode)) error("Visual with necessary capabilities not found");
  auto w = std::make_unique<Window>();
  w->id = static_cast<int>(t.windows.size()) + 1;
  w->title = title ? title : "";
  w->x = t.init_x, w->y = t.init_y;
  w->mode = t.init_mode;
  // GLUT_MULTISAMPLE: a 4-sample buffer (utahgl's OSMESA_SAMPLES_UTAHGL).
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         (t.init_mode & GLUT_DEPTH) ? 24 : 0,
                         OSMESA_SAMPLES_UTAHGL,
                         (t.init_mode & GLUT_MULTISAMPLE) ? 4 : 0,
                         0};
  w->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!w->context) error("glutCreateWindow: could not create a utahgl context");
  Window &win = *w;
  t.windows.push_back(std::move(w));
  reallocate(win, t.init_w, t.init_h);
  make_current(win);
  t.presenter->open(win);
  return win.id;
}

UTAHGLUT_EXPORT void glutDestroyWindow(int id) {
  require_init("glutDestroyWindow");
  if (Window *w = window_by_id(id)) destroy_window(*w);
}

UTAHGLUT_EXPORT int glutGetWindow(void) {
  require_init("glutGetWindow");
  Toolkit &t = toolkit();
  return t.current ? t.current->id : 0;
}

UTAHGLUT_EXPORT void glutSetWindow(int id) {
  require_init("glutSetWindow");
  Window *w = window_by_id(id);
  if (!w) return warning("glutSetWindow(): window ID %d not found!", id);
  make_current(*w);
}

static Window &current_window(const char *function) {
  require_init(function);
  Window *w = toolkit().current;
  if (!w) error("Function <%s> called with no current window defined.", function);
  return *w;
}

UTAHGLUT_EXPORT void glutSetWindowTitle(const char *title) {
  Window &w = current_window("glutSetWindowTitle");
  w.title = title ? title : "";
  toolkit().presenter->retitle(w);
}

UTAHGLUT_EXPORT void glutSetIconTitle(const char *title) {
  current_window("glutSetIconTitle");
  (void)title;
}

UTAHGLUT_EXPORT void glutReshapeWindow(int width, int height) {
  Window &w = current_window("glutReshapeWindow");
  reallocate(w, width, height);
  toolkit().presenter->move_resize(w);
}

UTAHGLUT_EXPORT void glutPositionWindow(int x, int y) {
  Window &w = current_window("glutPositionWindow");
  w.x = x, w.y = y;
  toolkit().presenter->move_resize(w);
}

UTAHGLUT_EXPORT void glutPostRedisplay(void) {
  current_window("glutPostRedisplay").redisplay = true;
}

UTAHGLUT_EXPORT void glutPostWindowRedisplay(int id) {
  require_init("glutPostWindowRedisplay");
  Window *w = window_by_id(id);
  if (!w) error("glutPostWindowRedisplay: window ID %d not found!", id);
  w->redisplay = true;
}

UTAHGLUT_EXPORT void glutSwapBuffers(void) {
  Window &w = current_window("glutSwapBuffers");
  glFlush();
  if (w.double_buffered()) present(w);
}

// Window-manager requests that mean nothing for a buffer of our own.
#define UTAHGLUT_WM_REQUEST(name) \
  UTAHGLUT_EXPORT void name(void) { current_window(#name); }
UTAHGLUT_WM_REQUEST(glutShowWindow)
UTAHGLUT_WM_REQUEST(glutHideWindow)
UTAHGLUT_WM_REQUEST(glutIconifyWindow)
UTAHGLUT_WM_REQUEST(glutPopWindow)
UTAHGLUT_WM_REQUEST(glutPushWindow)
UTAHGLUT_WM_REQUEST(glutFullScreen)
#undef UTAHGLUT_WM_REQUEST

UTAHGLUT_EXPORT void glutSetCursor(int cursor) {
  current_window("glutSetCursor");
  (void)cursor;
}

// The window callbacks: freeglut ignores them without a current window.
// GLUT 3 and freeglut refuse a NULL display callback.
#define UTAHGLUT_SETTER(name, setter, type, nullable)                                     \
  UTAHGLUT_EXPORT void setter(Callbacks::name##_fn callback) {                            \
    require_init(#setter);                                                                \
    if (!(nullable) && !callback)                                                         \
      error("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+"); \
    if (Window *w = toolkit().current) w->cb.name = callback;                             \
  }
UTAHGLUT_WINDOW_CALLBACKS(UTAHGLUT_SETTER)
#undef UTAHGLUT_SETTER

UTAHGLUT_EXPORT void glutWMCloseFunc(void (*callback)(void)) { glutCloseFunc(callback); }

UTAHGLUT_EXPORT void glutIdleFunc(void (*callback)(void)) {
  require_init("glutIdleFunc");
  toolkit().idle = callback;
}

UTAHGLUT_EXPORT void glutTimerFunc(unsigned int msecs, void (*callback)(int), int value) {
  require_init("glutTimerFunc");
  if (!callback) return;
  Toolkit &t = toolkit();
  int64_t due = t.presenter->elapsed_ms() + msecs;
  t.timers.emplace(due, Timer{callback, value});
}
