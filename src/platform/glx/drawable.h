// A GLX drawable's buffers (GLX 1.4 §2.2): utahgl renders into memory laid
// out as the X visual's ZPixmap image, and puts it onto the window or pixmap
// when GLX says the buffer becomes visible. Pbuffers stay in memory. Windows
// and pbuffers of double-buffered configurations have a back buffer of their
// own (fb.back), laid out as the front one; pixmaps have the front only, which
// BACK then names (their swap does nothing, §3.3.10).
#pragma once

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

#include <chrono>
#include <memory>
#include <vector>

#include "framebuffer/framebuffer.h"
#include "platform/glx/configs.h"

namespace utahgl::glx {

struct GlxDrawable {
  enum class Kind { kWindow, kPixmap, kPbuffer };

  Display* dpy = nullptr;  // null once the display is closed
  XID xid = None;
  Kind kind = Kind::kWindow;
  const FBConfig* config = nullptr;
  bool made_by_glx = false;  // glXCreateWindow/Pixmap/Pbuffer, not a plain window
  bool gone = false;         // the X drawable no longer exists
  Framebuffer fb;

  // GLX_PBUFFER attributes and glXSelectEvent's mask.
  bool preserved_contents = true;
  bool largest_pbuffer = false;
  int pbuffer_width = 0, pbuffer_height = 0;  // as asked: 0 is allowed
  unsigned long event_mask = 0;

  // GLX_EXT_swap_control: swaps at most every interval/60 s.
  int swap_interval = 0;
  std::chrono::steady_clock::time_point last_swap;

  GlxDrawable() = default;
  GlxDrawable(const GlxDrawable&) = delete;
  GlxDrawable& operator=(const GlxDrawable&) = delete;
  ~GlxDrawable();

  // Buffers of the given size, contents undefined; false when out of memory.
  bool allocate(int width, int height);
  // Puts the front colour buffer onto the X drawable and reads the
  // drawable's size back; false (and `gone`) when it no longer exists.
  bool present();
  // §3.3.10: the back buffer's contents become the front's (the back keeps
  // them, as with Mesa); nothing without a back buffer of its own.
  void swap();
  // The window's size now, with buffers to match; false when it is gone
  // (`gone`) or out of memory.
  bool follow_size();
  // Pixmaps: the X contents into the colour buffer, so GL sees X's drawing.
  void pull();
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

// The drawables utahgl knows, by display and XID.
std::shared_ptr<GlxDrawable> find_drawable(Display* dpy, XID xid);
void add_drawable(const std::shared_ptr<GlxDrawable>& d);
void remove_drawable(Display* dpy, XID xid);
// Called when a display closes: its drawables stop talking to it.
void forget_drawables(Display* dpy);

}  // namespace utahgl::glx
