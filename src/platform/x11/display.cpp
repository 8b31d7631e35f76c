#include "platform/x11/display.h"

#include "platform/x11/surface.h"

#include <X11/Xlibint.h>
#include <X11/extensions/XShm.h>

#include <cstdint>
#include <memory>

namespace utahgl::x11 {
namespace {

std::mutex g_registry;
std::vector<std::unique_ptr<DisplayInfo>> g_displays;

DisplayInfo* lookup(Display* dpy) {
  std::lock_guard lock(g_registry);
  for (const auto& d : g_displays)
    if (d->dpy == dpy) return d.get();
  return nullptr;
}

// The display's own requests in flight while quiet: 16-bit sequence numbers.
bool in_quiet_range(const DisplayInfo& d, unsigned sequence) {
  return ((sequence - d.quiet_start) & 0xffff) < 0x8000;
}

int on_error(Display* dpy, xError* err, XExtCodes*, int* ret_code) {
  DisplayInfo* d = lookup(dpy);
  if (!d) return False;
  std::lock_guard lock(d->quiet_mutex);
  if (d->quiet_depth == 0 || !in_quiet_range(*d, err->sequenceNumber)) return False;
  d->quiet_error = true;
  *ret_code = 0;
  return True;
}

int on_close(Display* dpy, XExtCodes*) {
  forget_surfaces(dpy);
  // The record stays, without its display: contexts may still point at its
  // configurations.
  std::lock_guard lock(g_registry);
  for (const auto& d : g_displays)
    if (d->dpy == dpy) d->dpy = nullptr;
  return 0;
}

std::unique_ptr<DisplayInfo> make_info(Display* dpy) {
  auto d = std::make_unique<DisplayInfo>();
  d->dpy = dpy;
  if (!XQueryExtension(dpy, "GLX", &d->glx_opcode, &d->event_base, &d->error_base))
    d->glx_opcode = d->event_base = d->error_base = 0;
  d->shm = XShmQueryExtension(dpy);
  int first_id = 1;
  for (int s = 0; s < ScreenCount(dpy); ++s) {
    d->screens.push_back(make_configs(dpy, s, first_id));
    first_id += static_cast<int>(d->screens.back().size());
  }
  XExtCodes* codes = XAddExtension(dpy);
  if (codes) {
    XESetCloseDisplay(dpy, codes->extension, on_close);
    XESetError(dpy, codes->extension, on_error);
  }
  return d;
}

}  // namespace

const std::vector<FBConfig>* DisplayInfo::configs(int screen) const {
  if (screen < 0 || screen >= static_cast<int>(screens.size())) return nullptr;
  return &screens[static_cast<size_t>(screen)];
}

// A range check per screen (addresses as integers: `c` may be any pointer);
// glxinfo asks every attribute of every configuration.
const FBConfig* DisplayInfo::find(const void* c) const {
  const auto at = reinterpret_cast<std::uintptr_t>(c);
  for (const auto& s : screens) {
    const auto first = reinterpret_cast<std::uintptr_t>(s.data());
    const auto offset = at - first;
    if (at >= first && offset < s.size() * sizeof(FBConfig) && offset % sizeof(FBConfig) == 0)
      return &s[offset / sizeof(FBConfig)];
  }
  return nullptr;
}

void DisplayInfo::choose(const FBConfig& c) {
  std::lock_guard lock(chosen_mutex_);
  std::erase_if(chosen_, [&](const FBConfig* f) { return f->visual_id == c.visual_id; });
  chosen_.push_back(&c);
}

// A visual not chosen is taken with the first (richest) configuration on it.
const FBConfig* DisplayInfo::for_visual(const XVisualInfo& vis) {
  {
    std::lock_guard lock(chosen_mutex_);
    for (const FBConfig* f : chosen_)
      if (f->visual_id == vis.visualid && f->screen == vis.screen) return f;
  }
  const std::vector<FBConfig>* all = configs(vis.screen);
  if (!all) return nullptr;
  for (const FBConfig& f : *all)
    if (f.visual_id == vis.visualid) return &f;
  return nullptr;
}

DisplayInfo* display_info(Display* dpy) {
  if (!dpy) return nullptr;
  if (DisplayInfo* d = lookup(dpy)) return d;
  auto made = make_info(dpy);  // Xlib is called outside the registry's lock
  std::lock_guard lock(g_registry);
  for (const auto& d : g_displays)
    if (d->dpy == dpy) return d.get();
  g_displays.push_back(std::move(made));
  return g_displays.back().get();
}

void begin_quiet(Display* dpy) {
  DisplayInfo* d = display_info(dpy);
  std::lock_guard lock(d->quiet_mutex);
  if (d->quiet_depth++ == 0) {
    d->quiet_start = NextRequest(dpy) & 0xffff;
    d->quiet_error = false;
  }
}

bool end_quiet(Display* dpy) {
  DisplayInfo* d = display_info(dpy);
  std::lock_guard lock(d->quiet_mutex);
  const bool clean = !d->quiet_error;
  if (--d->quiet_depth == 0) d->quiet_error = false;
  return clean;
}

}  // namespace utahgl::x11
