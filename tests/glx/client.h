// What the GLX client tests share: the X connection, the errors the server
// (or utahgl, as if it were the server) reported, images read back from X
// and from OSMesa, and their comparison.
#pragma once

// Before Xlib.h, whose None and Bool macros would break it.
#include <gtest/gtest.h>

#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/osmesa.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <X11/Xproto.h>  // first: glxproto.h (the GLX error codes) uses its types

#include <GL/glxproto.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

extern "C" {
#include "scene.h"
}

namespace glxtest {

// The connection every test uses (DISPLAY, opened in main after XInitThreads).
Display* display();
int glx_error_base();

// Errors delivered to the installed XSetErrorHandler since the last take().
struct XErrorRecord {
  int error_code, request_code, minor_code;
  XID resource;
};
std::vector<XErrorRecord> take_errors();
void install_error_handler();

// An image read back, RGB, bottom row first (GL's order).
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};
// Empty when the images match; otherwise the first differing pixel.
std::string compare(const Image& expected, const Image& actual);

// The drawable's pixels with XGetImage (a window must be mapped, unobscured).
Image read_x(Display* dpy, Drawable d, int width, int height);
// glReadPixels of the whole read buffer, RGBA, bottom row first.
std::vector<uint8_t> read_gl_rgba(int width, int height);
Image rgb_of(const std::vector<uint8_t>& rgba, int width, int height);

// A frame: what draw() renders into a buffer of the given size (the scene
// convention: glClearColor already set, draw() clears).
struct Frame {
  int width, height;
  int depth_bits;  // 0 or 24
  float clear[4];
  std::function<void()> draw;
  int stencil_bits = 0;  // 0 or 8
  int accum_bits = 0;    // 0 or 16 per channel
};
Frame frame_of(const scene& s);

// The frame through utahgl's OSMesa face into memory: the colour buffer, and
// readback()'s output when the scene has one.
struct OsmesaResult {
  Image image;
  std::vector<uint8_t> readback;
};
OsmesaResult render_osmesa(const Frame& f, const scene* s = nullptr);
// Frames drawn one after the other on one OSMesa context (each on a buffer of
// its size), as a GLX context draws them: state one leaves is the next one's.
std::vector<Image> render_osmesa_sequence(const std::vector<Frame>& frames);

// Configurations and windows.
// The configuration with exactly these depth, stencil and accumulation sizes.
GLXFBConfig choose_config(Display* dpy, bool double_buffer, int depth_bits, int drawable_bit,
                          int stencil_bits = 0, int accum_bits = 0);
::Window make_window(Display* dpy, GLXFBConfig config, int x, int y, int width, int height);
void wait_mapped(Display* dpy, ::Window w);

// A double-buffered window of width × height with depth_bits of depth, its
// context current and the projection glOrtho(0, width, 0, height, -1, 1).
struct CurrentWindow {
  CurrentWindow(int width, int height, int depth_bits);
  ~CurrentWindow();
  CurrentWindow(const CurrentWindow&) = delete;
  CurrentWindow& operator=(const CurrentWindow&) = delete;
  Display* dpy;
  GLXFBConfig config;
  GLXContext ctx;
  ::Window win;
};
void run_frame(const Frame& f);  // glClearColor, draw(), no flush

// The conformance scenes of `names` (each must exist), for parameterised tests.
std::vector<const scene*> scenes_named(std::initializer_list<const char*> names);
// A parameterised scene test's name: the scene's.
std::string scene_name(const testing::TestParamInfo<const scene*>& info);

}  // namespace glxtest
