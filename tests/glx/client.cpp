#include "client.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

extern "C" {
int scene_w, scene_h;  // the scenes' buffer size (scene.h)
}

namespace glxtest {
namespace {

Display* g_display = nullptr;
int g_error_base = 0;
std::mutex g_errors_mutex;
std::vector<XErrorRecord> g_errors;

int record_error(Display*, XErrorEvent* e) {
  std::lock_guard lock(g_errors_mutex);
  g_errors.push_back({e->error_code, e->request_code, e->minor_code, e->resourceid});
  return 0;
}

int channel(unsigned long pixel, unsigned long mask) {
  if (!mask) return 0;
  int shift = 0;
  while (!((mask >> shift) & 1)) ++shift;
  return static_cast<int>((pixel & mask) >> shift);
}

}  // namespace

Display* display() { return g_display; }
int glx_error_base() { return g_error_base; }

void install_error_handler() { XSetErrorHandler(record_error); }

std::vector<XErrorRecord> take_errors() {
  if (g_display) XSync(g_display, False);
  std::lock_guard lock(g_errors_mutex);
  return std::exchange(g_errors, {});
}

std::string compare(const Image& expected, const Image& actual) {
  char msg[256];
  if (expected.width != actual.width || expected.height != actual.height) {
    std::snprintf(msg, sizeof msg, "size %dx%d, expected %dx%d", actual.width, actual.height,
                  expected.width, expected.height);
    return msg;
  }
  size_t differing = 0, first = 0;
  for (size_t i = 0; i < expected.rgb.size(); i += 3) {
    if (expected.rgb[i] != actual.rgb[i] || expected.rgb[i + 1] != actual.rgb[i + 1] ||
        expected.rgb[i + 2] != actual.rgb[i + 2]) {
      if (differing++ == 0) first = i;
    }
  }
  if (!differing) return {};
  const int p = static_cast<int>(first / 3);
  std::snprintf(msg, sizeof msg,
                "%zu pixels differ; first at (%d, %d) from the bottom left: (%d, %d, %d), "
                "expected (%d, %d, %d)",
                differing, p % expected.width, p / expected.width, actual.rgb[first],
                actual.rgb[first + 1], actual.rgb[first + 2], expected.rgb[first],
                expected.rgb[first + 1], expected.rgb[first + 2]);
  return msg;
}

Image read_x(Display* dpy, Drawable d, int width, int height) {
  XSync(dpy, False);
  XImage* img = XGetImage(dpy, d, 0, 0, static_cast<unsigned>(width), static_cast<unsigned>(height),
                          AllPlanes, ZPixmap);
  Image out;
  if (!img) return out;
  out.width = width;
  out.height = height;
  out.rgb.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  // A pixmap has no visual, so no masks: its pixels are the default visual's.
  const Visual* v = DefaultVisual(dpy, DefaultScreen(dpy));
  if (!img->red_mask) {
    img->red_mask = v->red_mask;
    img->green_mask = v->green_mask;
    img->blue_mask = v->blue_mask;
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned long px = XGetPixel(img, x, y);
      uint8_t* o = &out.rgb[(static_cast<size_t>(height - 1 - y) * width + x) * 3];
      o[0] = static_cast<uint8_t>(channel(px, img->red_mask));
      o[1] = static_cast<uint8_t>(channel(px, img->green_mask));
      o[2] = static_cast<uint8_t>(channel(px, img->blue_mask));
    }
  }
  XDestroyImage(img);
  return out;
}

// The pixels as they are: the pack state and the pixel transfer a scene left
// behind (§4.3.2: scale, bias and maps apply to ReadPixels too) are set aside.
std::vector<uint8_t> read_gl_rgba(int width, int height) {
  std::vector<uint8_t> rgba(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  for (GLenum pname : {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                       GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST})
    glPixelStorei(pname, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (GLenum scale : {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE})
    glPixelTransferf(scale, 1.0f);
  for (GLenum bias : {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS})
    glPixelTransferf(bias, 0.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glPopAttrib();
  glPopClientAttrib();
  return rgba;
}

Image rgb_of(const std::vector<uint8_t>& rgba, int width, int height) {
  Image out{width, height, {}};
  out.rgb.reserve(rgba.size() / 4 * 3);
  for (size_t i = 0; i < rgba.size(); i += 4)
    out.rgb.insert(out.rgb.end(), {rgba[i], rgba[i + 1], rgba[i + 2]});
  return out;
}

Frame frame_of(const scene& s) {
  return {s.width,
          s.height,
          s.depth_bits ? 24 : 0,
          {s.clear[0], s.clear[1], s.clear[2], s.clear[3]},
          s.draw,
          s.stencil_bits,
          s.accum_bits};
}

void run_frame(const Frame& f) {
  scene_w = f.width;
  scene_h = f.height;
  glClearColor(f.clear[0], f.clear[1], f.clear[2], f.clear[3]);
  f.draw();
}

OsmesaResult render_osmesa(const Frame& f, const scene* s) {
  OsmesaResult r;
  OSMesaContext ctx =
      OSMesaCreateContextExt(OSMESA_RGBA, f.depth_bits, f.stencil_bits, f.accum_bits, nullptr);
  EXPECT_NE(ctx, nullptr);
  if (!ctx) return r;
  std::vector<uint8_t> buf(static_cast<size_t>(f.width) * static_cast<size_t>(f.height) * 4);
  EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, f.width, f.height));
  run_frame(f);
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  if (s && s->readback) {
    r.readback.resize(buf.size());
    s->readback(r.readback.data(), f.width, f.height);
  }
  OSMesaDestroyContext(ctx);
  r.image = rgb_of(buf, f.width, f.height);
  return r;
}

std::vector<Image> render_osmesa_sequence(const std::vector<Frame>& frames) {
  std::vector<Image> out;
  if (frames.empty()) return out;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, frames[0].depth_bits,
                                             frames[0].stencil_bits, frames[0].accum_bits, nullptr);
  EXPECT_NE(ctx, nullptr);
  if (!ctx) return out;
  for (const Frame& f : frames) {
    std::vector<uint8_t> buf(static_cast<size_t>(f.width) * static_cast<size_t>(f.height) * 4);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, f.width, f.height));
    run_frame(f);
    glFinish();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    out.push_back(rgb_of(buf, f.width, f.height));
  }
  OSMesaDestroyContext(ctx);
  return out;
}

GLXFBConfig choose_config(Display* dpy, bool double_buffer, int depth_bits, int drawable_bit,
                          int stencil_bits, int accum_bits) {
  const int attribs[] = {GLX_DRAWABLE_TYPE,
                         drawable_bit,
                         GLX_RENDER_TYPE,
                         GLX_RGBA_BIT,
                         GLX_DOUBLEBUFFER,
                         double_buffer,
                         GLX_RED_SIZE,
                         8,
                         GLX_GREEN_SIZE,
                         8,
                         GLX_BLUE_SIZE,
                         8,
                         GLX_ALPHA_SIZE,  // as the OSMesa reference, RGBA
                         8,
                         GLX_DEPTH_SIZE,
                         depth_bits,
                         GLX_STENCIL_SIZE,
                         stencil_bits,
                         GLX_ACCUM_RED_SIZE,
                         accum_bits,
                         None};
  int n = 0;
  GLXFBConfig* configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
  GLXFBConfig chosen = nullptr;
  for (int i = 0; i < n && !chosen; ++i) {
    int depth = -1, stencil = -1, accum = -1;
    glXGetFBConfigAttrib(dpy, configs[i], GLX_DEPTH_SIZE, &depth);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_STENCIL_SIZE, &stencil);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_ACCUM_RED_SIZE, &accum);
    if (depth == depth_bits && stencil == stencil_bits && accum == accum_bits) chosen = configs[i];
  }
  if (configs) XFree(configs);
  return chosen;
}

CurrentWindow::CurrentWindow(int width, int height, int depth_bits)
    : dpy(display()),
      config(choose_config(dpy, true, depth_bits, GLX_WINDOW_BIT)),
      ctx(glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, nullptr, True)),
      win(make_window(dpy, config, 0, 0, width, height)) {
  EXPECT_TRUE(glXMakeCurrent(dpy, win, ctx));
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

CurrentWindow::~CurrentWindow() {
  glXMakeCurrent(dpy, None, nullptr);
  if (ctx) glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
}

::Window make_window(Display* dpy, GLXFBConfig config, int x, int y, int width, int height) {
  XVisualInfo* vi = glXGetVisualFromFBConfig(dpy, config);
  if (!vi) return None;
  const ::Window root = RootWindow(dpy, vi->screen);
  XSetWindowAttributes a{};
  a.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
  a.background_pixmap = None;  // the server paints nothing over GL's pixels
  a.border_pixel = 0;
  a.override_redirect = True;
  a.event_mask = StructureNotifyMask | ExposureMask;
  const ::Window w = XCreateWindow(
      dpy, root, x, y, static_cast<unsigned>(width), static_cast<unsigned>(height), 0, vi->depth,
      InputOutput, vi->visual,
      CWColormap | CWBackPixmap | CWBorderPixel | CWOverrideRedirect | CWEventMask, &a);
  XFree(vi);
  XMapWindow(dpy, w);
  wait_mapped(dpy, w);
  return w;
}

void wait_mapped(Display* dpy, ::Window w) {
  XEvent e;
  do XWindowEvent(dpy, w, StructureNotifyMask, &e);
  while (e.type != MapNotify);
}

std::vector<const scene*> scenes_named(std::initializer_list<const char*> names) {
  std::vector<const scene*> out;
  for (const char* name : names) {
    const scene* s = scene_find(name);
    EXPECT_NE(s, nullptr) << name;
    if (s) out.push_back(s);
  }
  return out;
}

std::string scene_name(const testing::TestParamInfo<const scene*>& info) {
  return info.param->name;
}

}  // namespace glxtest

int main(int argc, char** argv) {
  XInitThreads();
  testing::InitGoogleTest(&argc, argv);
  glxtest::g_display = XOpenDisplay(nullptr);
  if (!glxtest::g_display) {
    std::fprintf(stderr, "cannot open the X display (DISPLAY=%s)\n", std::getenv("DISPLAY"));
    return 1;
  }
  int event_base = 0;
  if (!glXQueryExtension(glxtest::g_display, &glxtest::g_error_base, &event_base)) return 1;
  glxtest::install_error_handler();
  const int status = RUN_ALL_TESTS();
  XCloseDisplay(glxtest::g_display);  // frees what utahgl's GLX keeps for it (LSan checks)
  return status;
}
