// The one presentation path of the GLX and EGL faces: a drawable's (GLX 1.4
// §2.2) or surface's (EGL 1.5 §2.2.2) buffers. utahgl renders into memory laid
// out as the X visual's ZPixmap image, and puts it onto the window or pixmap
// when the face says the buffer becomes visible. Pbuffers stay in memory (and
// need no X display: EGL's surfaceless platform). Windows and pbuffers of
// double-buffered configurations have a back buffer of their own (fb.back),
// laid out as the front one; pixmaps have the front only, which BACK then
// names (their swap does nothing, GLX §3.3.10, EGL §3.10.1).
#pragma once

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

#include <chrono>
#include <memory>
#include <vector>

#include "framebuffer/framebuffer.h"
#include "platform/x11/configs.h"

namespace utahgl {
struct Context;
}

namespace utahgl::x11 {

struct Surface {
  enum class Kind { kWindow, kPixmap, kPbuffer };

  Display* dpy = nullptr;  // null once the display is closed
  XID xid = None;
  Kind kind = Kind::kWindow;
  const FBConfig* config = nullptr;
  bool created = false;  // by glXCreateWindow/Pixmap/Pbuffer or eglCreate*Surface, not a
                         // plain window met in glXMakeCurrent
  bool gone = false;     // the X drawable no longer exists
  Framebuffer fb;

  // The pbuffer attributes (GLX_PBUFFER_*, EGL_LARGEST_PBUFFER) and glXSelectEvent's mask.
  bool preserved_contents = true;
  bool largest_pbuffer = false;
  int pbuffer_width = 0, pbuffer_height = 0;  // as asked: 0 is allowed
  unsigned long event_mask = 0;

  // GLX_EXT_swap_control, eglSwapInterval: swaps at most every interval/60 s.
  int swap_interval = 0;
  std::chrono::steady_clock::time_point last_swap;

  Surface() = default;
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  ~Surface();

  // Buffers of the given size, contents undefined; false when out of memory.
  bool allocate(int width, int height);
  // Puts the front colour buffer onto the X drawable and reads the
  // drawable's size back; false (and `gone`) when it no longer exists.
  bool present();
  // GLX §3.3.10, EGL §3.10.1: the back buffer's contents become the front's (the back keeps
  // them, as with Mesa); nothing without a back buffer of its own.
  void swap();
  // The window's size now, with buffers to match; false when it is gone
  // (`gone`) or out of memory.
  bool follow_size();
  // Pixmaps: the X contents into the colour buffer, so GL sees X's drawing.
  void pull();
  // Waits out the swap interval since the last swap (GLX_EXT_swap_control,
  // EGL §3.10.3).
  void pace();
  // eglCopyBuffers (EGL §3.10.2): the front colour buffer onto a pixmap of
  // the same size and depth.
  enum class CopyResult { kDone, kMismatch, kBadPixmap };
  CopyResult copy_to(Pixmap target);
  // Forgets the display: nothing is sent to it any more.
  void detach();
  // Whether glFlush/glFinish show the front buffer, with `draw_buffer` the
  // context's DRAW_BUFFER: always for single-buffered windows and pixmaps;
  // for double-buffered windows while the front is drawn (§4.2.1), the back
  // being shown by swaps.
  bool shows_on_flush(GLenum draw_buffer) const;

 private:
  XImage* image_ = nullptr;
  XShmSegmentInfo shm_{};
  bool shm_attached_ = false;
  std::vector<uint8_t> pixels_;       // the front buffer when not in shared memory
  std::vector<uint8_t> back_pixels_;  // the back buffer, rows as the front's
  GC gc_ = nullptr;

  bool make_shm_image(int width, int height);
  bool make_image(int width, int height);
  void release_image();
  void drop_buffers();
  void lay_out(uint8_t* data, int width, int height, ptrdiff_t row_bytes);
  bool has_back() const { return kind != Kind::kPixmap && config->double_buffer; }
  void make_back(int height);
  bool geometry(int& width, int& height);
};

// A surface of `kind` on the X drawable `xid` (None and a null `dpy` for a
// pbuffer of no display), with no buffers yet. Every surface made here stops
// talking to its display when the display closes.
std::shared_ptr<Surface> make_surface(Display* dpy, XID xid, Surface::Kind kind,
                                      const FBConfig& config);
// Called when a display closes: its surfaces stop talking to it.
void forget_surfaces(Display* dpy);

// What makes a utahgl context render into surfaces (either may be null: no
// framebuffer): its framebuffers, the implicit flush showing a
// single-buffered window (§5.5) and the window size followed at glViewport.
// The face keeps both surfaces alive while they are attached.
void attach(Context& gl, Surface* draw, Surface* read);
// The implicit glFlush of the surface left, then no framebuffer.
void detach(Context& gl);
// The buffers follow the window: the context sees the new size (and redoes
// what depends on it) from the next command on. False when the window is
// gone or memory ran out.
bool follow(Context& gl, Surface& s);

}  // namespace utahgl::x11
