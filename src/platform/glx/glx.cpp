// GLX 1.4 over Xlib: what the display offers (§3.2, §3.3.1-§3.3.6), the
// drawables GLX makes (§3.3.4, §3.3.5) and the entry points by name.
#include <X11/Xproto.h>  // first: glxproto.h uses its types

#include <GL/glxproto.h>

#include <cstdlib>
#include <mutex>
#include <string_view>
#include <unordered_map>

#include "api/entry.h"
#include "platform/glx/context.h"
#include "platform/glx/display.h"
#include "platform/procs.h"
#include "state/limits.h"

namespace utahgl::glx {
namespace {

constexpr const char* kVendor = "utahgl";
constexpr const char* kVersion = "1.4";
constexpr const char* kExtensions =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address "
    "GLX_ARB_multisample "
    "GLX_EXT_swap_control GLX_MESA_swap_control GLX_SGI_swap_control";

const char* glx_string(int name) {
  switch (name) {
    case GLX_VENDOR: return kVendor;
    case GLX_VERSION: return kVersion;
    case GLX_EXTENSIONS: return kExtensions;
    default: return nullptr;
  }
}

// An array the client frees with XFree (which is free()).
GLXFBConfig* config_array(const std::vector<const FBConfig*>& configs, int* nelements) {
  if (nelements) *nelements = 0;
  if (configs.empty()) return nullptr;
  auto* out = static_cast<GLXFBConfig*>(std::malloc(configs.size() * sizeof(GLXFBConfig)));
  if (!out) return nullptr;
  for (size_t i = 0; i < configs.size(); ++i)
    out[i] = reinterpret_cast<GLXFBConfig>(const_cast<FBConfig*>(configs[i]));
  if (nelements) *nelements = static_cast<int>(configs.size());
  return out;
}

XVisualInfo* visual_info(Display* dpy, const FBConfig& c) {
  XVisualInfo templ{};
  templ.visualid = c.visual_id;
  templ.screen = c.screen;
  int n = 0;
  return XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &templ, &n);
}

const FBConfig* config_of(Display* dpy, GLXFBConfig config) {
  const DisplayInfo* info = display_info(dpy);
  return info ? info->find(config) : nullptr;
}

struct XDrawableInfo {
  int screen = -1;
  int width = 0, height = 0;
  int depth = 0;
  Visual* visual = nullptr;  // windows only
};

int screen_of(Display* dpy, ::Window root) {
  for (int s = 0; s < ScreenCount(dpy); ++s)
    if (RootWindow(dpy, s) == root) return s;
  return -1;
}

bool window_info(Display* dpy, ::Window w, XDrawableInfo& out) {
  XWindowAttributes a{};
  Status st = 0;
  if (!quietly(dpy, [&] { st = XGetWindowAttributes(dpy, w, &a); }) || !st) return false;
  out = {screen_of(dpy, a.root), a.width, a.height, a.depth, a.visual};
  return true;
}

bool pixmap_info(Display* dpy, Pixmap p, XDrawableInfo& out) {
  ::Window root;
  int x, y;
  unsigned w = 0, h = 0, border, depth = 0;
  Status st = 0;
  if (!quietly(dpy, [&] { st = XGetGeometry(dpy, p, &root, &x, &y, &w, &h, &border, &depth); }) ||
      !st)
    return false;
  out = {screen_of(dpy, root), static_cast<int>(w), static_cast<int>(h), static_cast<int>(depth),
         nullptr};
  return true;
}

std::shared_ptr<GlxDrawable> make_drawable(Display* dpy, XID xid, GlxDrawable::Kind kind,
                                           const FBConfig& config, bool by_glx) {
  auto d = x11::make_surface(dpy, xid, kind, config);
  d->created = by_glx;
  return d;
}

// §3.3.4 glXCreateWindow and the window of glXMakeCurrent: on the config's
// screen, with a visual whose pixels are laid out as the config's.
int check_window(Display* dpy, ::Window win, const FBConfig& config) {
  XDrawableInfo w;
  if (!window_info(dpy, win, w)) return BadWindow;
  ColorFormat f;
  if (w.screen != config.screen || !x11::visual_format(dpy, w.visual, w.depth, f) ||
      f != config.format)
    return BadMatch;
  return Success;
}

std::shared_ptr<GlxDrawable> make_pixmap(Display* dpy, const FBConfig& c, Pixmap pixmap,
                                         int minor) {
  if (find_drawable(dpy, pixmap)) return x_error(dpy, BadAlloc, pixmap, minor), nullptr;
  XDrawableInfo p;
  if (!pixmap_info(dpy, pixmap, p)) return x_error(dpy, BadPixmap, pixmap, minor), nullptr;
  if (p.screen != c.screen || p.depth != c.visual_depth)
    return x_error(dpy, BadMatch, pixmap, minor), nullptr;
  auto d = make_drawable(dpy, pixmap, GlxDrawable::Kind::kPixmap, c, true);
  if (!d->allocate(p.width, p.height)) return x_error(dpy, BadAlloc, pixmap, minor), nullptr;
  add_drawable(d);
  return d;
}

// GLX_PBUFFER_WIDTH/HEIGHT beyond the largest: an error, or the largest when
// GLX_LARGEST_PBUFFER asks for it (§3.3.5).
int pbuffer_attribs(const int* attribs, int& width, int& height, bool& preserved, bool& largest) {
  for (const int* p = attribs; p && p[0] != None; p += 2) {
    switch (p[0]) {
      case GLX_PBUFFER_WIDTH: width = p[1]; break;
      case GLX_PBUFFER_HEIGHT: height = p[1]; break;
      case GLX_PRESERVED_CONTENTS: preserved = p[1] != False; break;
      case GLX_LARGEST_PBUFFER: largest = p[1] != False; break;
      default: return BadValue;
    }
  }
  if (width < 0 || height < 0) return BadValue;
  if (width > kMaxFramebufferDim || height > kMaxFramebufferDim) {
    if (!largest) return BadAlloc;
    width = std::min(width, kMaxFramebufferDim);
    height = std::min(height, kMaxFramebufferDim);
  }
  return Success;
}

void destroy_glx_drawable(Display* dpy, XID xid, GlxDrawable::Kind kind, int glx_code, int minor) {
  std::shared_ptr<GlxDrawable> d = dpy ? find_drawable(dpy, xid) : nullptr;
  if (!d || d->kind != kind || !d->created) return glx_error(dpy, glx_code, xid, minor);
  remove_drawable(dpy, xid);  // a context it is current to keeps it until released
}

// Never destroyed (nor is what it holds): a library loaded with dlopen after a
// program registered its atexit handlers (waffle loads libGL/libEGL so for
// piglit) has its statics destroyed before those handlers, which still call in.
std::mutex& g_drawables_mutex = *new std::mutex;
std::vector<std::shared_ptr<GlxDrawable>>& g_drawables =
    *new std::vector<std::shared_ptr<GlxDrawable>>;

}  // namespace

// Drawables of a closed display (detached: no display) are dropped as others come.
std::shared_ptr<GlxDrawable> find_drawable(Display* dpy, XID xid) {
  std::lock_guard lock(g_drawables_mutex);
  for (const auto& d : g_drawables)
    if (d->dpy == dpy && d->xid == xid) return d;
  return nullptr;
}

void add_drawable(const std::shared_ptr<GlxDrawable>& d) {
  std::lock_guard lock(g_drawables_mutex);
  std::erase_if(g_drawables, [](const auto& known) { return known->dpy == nullptr; });
  g_drawables.push_back(d);
}

void remove_drawable(Display* dpy, XID xid) {
  std::lock_guard lock(g_drawables_mutex);
  std::erase_if(g_drawables, [&](const auto& d) { return d->dpy == dpy && d->xid == xid; });
}

bool compatible(const FBConfig& a, const FBConfig& b) {
  return a.screen == b.screen && a.format == b.format;
}

std::shared_ptr<GlxDrawable> drawable_for(Display* dpy, XID xid, const FBConfig& config) {
  std::shared_ptr<GlxDrawable> d = find_drawable(dpy, xid);
  if (d && d->gone && !d->created) {
    remove_drawable(dpy, xid);  // a window destroyed: the XID may name a new one
    d = nullptr;
  }
  if (d) {
    if (d->gone) return glx_error(dpy, GLXBadDrawable, xid, X_GLXMakeCurrent), nullptr;
    if (!compatible(*d->config, config))
      return x_error(dpy, BadMatch, xid, X_GLXMakeCurrent), nullptr;
    const bool same = d->config->alpha_size == config.alpha_size &&
                      d->config->depth_size == config.depth_size &&
                      d->config->stencil_size == config.stencil_size &&
                      d->config->accum_size == config.accum_size &&
                      d->config->double_buffer == config.double_buffer;
    if (!same) {
      d->config = &config;  // the buffers of the context's configuration
      if (d->fb.width > 0 && !d->allocate(d->fb.width, d->fb.height))
        return x_error(dpy, BadAlloc, xid, X_GLXMakeCurrent), nullptr;
    }
    return d;
  }
  const int status = check_window(dpy, xid, config);
  if (status == BadWindow) return glx_error(dpy, GLXBadDrawable, xid, X_GLXMakeCurrent), nullptr;
  if (status != Success) return x_error(dpy, status, xid, X_GLXMakeCurrent), nullptr;
  d = make_drawable(dpy, xid, GlxDrawable::Kind::kWindow, config, false);
  add_drawable(d);
  return d;
}

}  // namespace utahgl::glx

using namespace utahgl;
using namespace utahgl::glx;

// The client side renders: GLX works whether or not the server has it, and
// reports errors with the server's GLX codes when it does.
UTAHGL_EXPORT Bool glXQueryExtension(Display* dpy, int* error_base, int* event_base) {
  const DisplayInfo* info = display_info(dpy);
  if (!info) return False;
  if (error_base) *error_base = info->error_base;
  if (event_base) *event_base = info->event_base;
  return True;
}

UTAHGL_EXPORT Bool glXQueryVersion(Display* dpy, int* major, int* minor) {
  if (!display_info(dpy)) return False;
  if (major) *major = 1;
  if (minor) *minor = 4;
  return True;
}

UTAHGL_EXPORT const char* glXQueryExtensionsString(Display* dpy, int screen) {
  const DisplayInfo* info = display_info(dpy);
  return info && info->configs(screen) ? kExtensions : nullptr;
}

UTAHGL_EXPORT const char* glXQueryServerString(Display* dpy, int screen, int name) {
  const DisplayInfo* info = display_info(dpy);
  return info && info->configs(screen) ? glx_string(name) : nullptr;
}

UTAHGL_EXPORT const char* glXGetClientString(Display*, int name) { return glx_string(name); }

UTAHGL_EXPORT XVisualInfo* glXChooseVisual(Display* dpy, int screen, int* attribs) {
  DisplayInfo* info = display_info(dpy);
  const std::vector<FBConfig>* all = info ? info->configs(screen) : nullptr;
  const FBConfig* c = all ? choose_visual_config(*all, attribs) : nullptr;
  if (!c) return nullptr;
  info->choose(*c);
  return visual_info(dpy, *c);
}

// §3.4: a visual no configuration uses answers only GLX_USE_GL, with False.
UTAHGL_EXPORT int glXGetConfig(Display* dpy, XVisualInfo* vis, int attribute, int* value) {
  DisplayInfo* info = display_info(dpy);
  if (!info) return GLX_NO_EXTENSION;
  if (!vis || !value) return GLX_BAD_VISUAL;
  const FBConfig* c = info->for_visual(*vis);
  if (!c) {
    if (attribute != GLX_USE_GL) return GLX_BAD_VISUAL;
    *value = False;
    return Success;
  }
  return glx::attribute(*c, attribute, *value) ? Success : GLX_BAD_ATTRIBUTE;
}

UTAHGL_EXPORT GLXFBConfig* glXGetFBConfigs(Display* dpy, int screen, int* nelements) {
  const DisplayInfo* info = display_info(dpy);
  const std::vector<FBConfig>* all = info ? info->configs(screen) : nullptr;
  std::vector<const FBConfig*> list;
  if (all)
    for (const FBConfig& c : *all) list.push_back(&c);
  return config_array(list, nelements);
}

UTAHGL_EXPORT GLXFBConfig* glXChooseFBConfig(Display* dpy, int screen, const int* attribs,
                                             int* nelements) {
  const DisplayInfo* info = display_info(dpy);
  const std::vector<FBConfig>* all = info ? info->configs(screen) : nullptr;
  std::vector<const FBConfig*> list;
  if (!all || !choose_configs(*all, attribs, list)) list.clear();
  return config_array(list, nelements);
}

UTAHGL_EXPORT int glXGetFBConfigAttrib(Display* dpy, GLXFBConfig config, int attribute,
                                       int* value) {
  if (!display_info(dpy)) return GLX_NO_EXTENSION;
  const FBConfig* c = config_of(dpy, config);
  if (!c) return GLXBadFBConfig;
  if (!value || !glx::attribute(*c, attribute, *value)) return GLX_BAD_ATTRIBUTE;
  return Success;
}

UTAHGL_EXPORT XVisualInfo* glXGetVisualFromFBConfig(Display* dpy, GLXFBConfig config) {
  const FBConfig* c = config_of(dpy, config);
  return c ? visual_info(dpy, *c) : nullptr;
}

UTAHGL_EXPORT GLXWindow glXCreateWindow(Display* dpy, GLXFBConfig config, ::Window win,
                                        const int* attribs) {
  const FBConfig* c = config_of(dpy, config);
  if (!c) return glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreateWindow), None;
  if (attribs && attribs[0] != None) return x_error(dpy, BadValue, win, X_GLXCreateWindow), None;
  std::shared_ptr<GlxDrawable> known = find_drawable(dpy, win);
  if (known && known->gone) {
    remove_drawable(dpy, win);
    known = nullptr;
  }
  if (known && known->created) return x_error(dpy, BadAlloc, win, X_GLXCreateWindow), None;
  const int status = check_window(dpy, win, *c);
  if (status != Success) return x_error(dpy, status, win, X_GLXCreateWindow), None;
  if (known) {
    known->created = true;
    return win;
  }
  add_drawable(make_drawable(dpy, win, GlxDrawable::Kind::kWindow, *c, true));
  return win;  // the GLXWindow is named by the window's XID
}

UTAHGL_EXPORT void glXDestroyWindow(Display* dpy, GLXWindow win) {
  destroy_glx_drawable(dpy, win, GlxDrawable::Kind::kWindow, GLXBadWindow, X_GLXDestroyWindow);
}

UTAHGL_EXPORT GLXPixmap glXCreatePixmap(Display* dpy, GLXFBConfig config, Pixmap pixmap,
                                        const int* attribs) {
  const FBConfig* c = config_of(dpy, config);
  if (!c) return glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreatePixmap), None;
  if (attribs && attribs[0] != None) return x_error(dpy, BadValue, pixmap, X_GLXCreatePixmap), None;
  return make_pixmap(dpy, *c, pixmap, X_GLXCreatePixmap) ? pixmap : None;
}

UTAHGL_EXPORT void glXDestroyPixmap(Display* dpy, GLXPixmap pixmap) {
  destroy_glx_drawable(dpy, pixmap, GlxDrawable::Kind::kPixmap, GLXBadPixmap, X_GLXDestroyPixmap);
}

UTAHGL_EXPORT GLXPixmap glXCreateGLXPixmap(Display* dpy, XVisualInfo* vis, Pixmap pixmap) {
  DisplayInfo* info = display_info(dpy);
  if (!info) return None;
  const FBConfig* c = vis ? info->for_visual(*vis) : nullptr;
  if (!c) return x_error(dpy, BadValue, vis ? vis->visualid : 0, X_GLXCreateGLXPixmap), None;
  return make_pixmap(dpy, *c, pixmap, X_GLXCreateGLXPixmap) ? pixmap : None;
}

UTAHGL_EXPORT void glXDestroyGLXPixmap(Display* dpy, GLXPixmap pixmap) {
  destroy_glx_drawable(dpy, pixmap, GlxDrawable::Kind::kPixmap, GLXBadPixmap,
                       X_GLXDestroyGLXPixmap);
}

UTAHGL_EXPORT GLXPbuffer glXCreatePbuffer(Display* dpy, GLXFBConfig config, const int* attribs) {
  const FBConfig* c = config_of(dpy, config);
  if (!c) return glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreatePbuffer), None;
  int width = 0, height = 0;
  bool preserved = true, largest = false;
  const int status = pbuffer_attribs(attribs, width, height, preserved, largest);
  if (status != Success) return x_error(dpy, status, 0, X_GLXCreatePbuffer), None;
  auto d = make_drawable(dpy, new_xid(dpy), GlxDrawable::Kind::kPbuffer, *c, true);
  d->preserved_contents = preserved;
  d->largest_pbuffer = largest;
  d->pbuffer_width = width;
  d->pbuffer_height = height;
  if (!d->allocate(width, height)) return x_error(dpy, BadAlloc, 0, X_GLXCreatePbuffer), None;
  add_drawable(d);
  return d->xid;
}

UTAHGL_EXPORT void glXDestroyPbuffer(Display* dpy, GLXPbuffer pbuf) {
  destroy_glx_drawable(dpy, pbuf, GlxDrawable::Kind::kPbuffer, GLXBadPbuffer, X_GLXDestroyPbuffer);
}

UTAHGL_EXPORT void glXQueryDrawable(Display* dpy, GLXDrawable draw, int attribute,
                                    unsigned int* value) {
  std::shared_ptr<GlxDrawable> d = dpy ? find_drawable(dpy, draw) : nullptr;
  if (!d || d->gone) return glx_error(dpy, GLXBadDrawable, draw, X_GLXGetDrawableAttributes);
  if (!value) return;
  const bool pbuffer = d->kind == GlxDrawable::Kind::kPbuffer;
  switch (attribute) {
    case GLX_WIDTH: *value = static_cast<unsigned>(pbuffer ? d->pbuffer_width : d->fb.width); break;
    case GLX_HEIGHT:
      *value = static_cast<unsigned>(pbuffer ? d->pbuffer_height : d->fb.height);
      break;
    case GLX_PRESERVED_CONTENTS: *value = d->preserved_contents; break;
    case GLX_LARGEST_PBUFFER: *value = d->largest_pbuffer; break;
    case GLX_FBCONFIG_ID: *value = static_cast<unsigned>(d->config->id); break;
    case GLX_SWAP_INTERVAL_EXT: *value = static_cast<unsigned>(d->swap_interval); break;
    case GLX_MAX_SWAP_INTERVAL_EXT: *value = 1000; break;
    default: x_error(dpy, BadValue, draw, X_GLXGetDrawableAttributes); break;
  }
}

// utahgl's pbuffers are never clobbered, so no GLX_PBUFFER_CLOBBER event is sent.
UTAHGL_EXPORT void glXSelectEvent(Display* dpy, GLXDrawable draw, unsigned long mask) {
  std::shared_ptr<GlxDrawable> d = dpy ? find_drawable(dpy, draw) : nullptr;
  if (!d) return glx_error(dpy, GLXBadDrawable, draw, X_GLXChangeDrawableAttributes);
  d->event_mask = mask;
}

UTAHGL_EXPORT void glXGetSelectedEvent(Display* dpy, GLXDrawable draw, unsigned long* mask) {
  std::shared_ptr<GlxDrawable> d = dpy ? find_drawable(dpy, draw) : nullptr;
  if (!d) return glx_error(dpy, GLXBadDrawable, draw, X_GLXGetDrawableAttributes);
  if (mask) *mask = d->event_mask;
}

UTAHGL_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
  if (!name) return nullptr;
  static const std::unordered_map<std::string_view, __GLXextFuncPtr> table = {
#define UTAHGL_GLX_FUNCTION(f) {#f, reinterpret_cast<__GLXextFuncPtr>(&f)},
#include "platform/glx/functions.inc"
#undef UTAHGL_GLX_FUNCTION
  };
  const std::string_view n(reinterpret_cast<const char*>(name));
  const auto it = table.find(n);
  return it != table.end() ? it->second : reinterpret_cast<__GLXextFuncPtr>(platform::gl_proc(n));
}

UTAHGL_EXPORT __GLXextFuncPtr glXGetProcAddress(const GLubyte* name) {
  return glXGetProcAddressARB(name);
}
