// What utahgl keeps per X connection, for GLX and EGL alike: the server's GLX
// codes for the errors GLX reports, whether MIT-SHM works, and the
// configurations of each screen. Errors of utahgl's own requests (a window
// destroyed under it) are kept from the client's error handler.
#pragma once

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <mutex>
#include <vector>

#include "platform/x11/configs.h"

namespace utahgl::x11 {

struct DisplayInfo {
  Display* dpy = nullptr;
  int glx_opcode = 0;  // the server's GLX request code, 0 when it has none
  int event_base = 0;
  int error_base = 0;
  bool shm = false;  // MIT-SHM, until an attach fails
  std::mutex quiet_mutex;
  int quiet_depth = 0;  // requests in flight whose errors are swallowed
  unsigned long quiet_start = 0;
  bool quiet_error = false;
  std::vector<std::vector<FBConfig>> screens;  // every screen's configurations

  const std::vector<FBConfig>* configs(int screen) const;
  // The configuration `c` points to when it is one of this display's.
  const FBConfig* find(const void* c) const;

  // glXChooseVisual's last choice for each visual, so that glXGetConfig and
  // glXCreateContext see the buffers asked for where visuals are shared.
  void choose(const FBConfig& c);
  const FBConfig* for_visual(const XVisualInfo& vis);

 private:
  std::mutex chosen_mutex_;
  std::vector<const FBConfig*> chosen_;
};

// The display's record, made on first use; nullptr for a null display. When
// the display closes, the record stays (contexts may point at its
// configurations) but no longer answers for it.
DisplayInfo* display_info(Display* dpy);

// The two halves of quietly.
void begin_quiet(Display* dpy);
bool end_quiet(Display* dpy);

// Runs `requests`, which must end in a round trip, with the X errors they
// cause swallowed; true when none arrived.
template <typename F>
bool quietly(Display* dpy, F&& requests) {
  begin_quiet(dpy);
  requests();
  return end_quiet(dpy);
}

}  // namespace utahgl::x11
