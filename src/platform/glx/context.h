// A GLX rendering context (GLX 1.4 §2.1, §3.3.7): utahgl's GL state, the
// configuration it renders with and the drawables it is bound to.
#pragma once

#include <GL/glx.h>

#include <memory>

#include "platform/glx/configs.h"
#include "platform/x11/surface.h"
#include "state/context.h"

namespace utahgl::glx {

// A GLX drawable is the presentation path's surface (platform/x11/surface.h).
using GlxDrawable = x11::Surface;

// The drawables GLX knows, by display and XID.
std::shared_ptr<GlxDrawable> find_drawable(Display* dpy, XID xid);
void add_drawable(const std::shared_ptr<GlxDrawable>& d);
void remove_drawable(Display* dpy, XID xid);

struct GlxContext {
  utahgl::Context gl;
  Display* dpy = nullptr;
  const FBConfig* config = nullptr;
  std::shared_ptr<GlxDrawable> draw, read;
  bool current = false;          // current to some thread
  bool destroy_pending = false;  // glXDestroyContext while current
};

inline GLXContext handle(GlxContext* c) { return reinterpret_cast<GLXContext>(c); }

// The context `ctx` names when it is a live one, else nullptr.
GlxContext* live_context(GLXContext ctx);

// The calling thread's current context and drawables (GLX 1.4 §3.3.7).
struct Current {
  GlxContext* context = nullptr;
  Display* dpy = nullptr;
  GLXDrawable draw = None, read = None;
};
Current& current();

// The drawable for `xid`: a known GLX drawable, or a window seen for the first
// time. Reports the GLX error and returns nullptr when it cannot be used with
// `config`.
std::shared_ptr<GlxDrawable> drawable_for(Display* dpy, XID xid, const FBConfig& config);

// Whether drawables of `a` and `b` share a buffer layout (same screen and pixels).
bool compatible(const FBConfig& a, const FBConfig& b);

}  // namespace utahgl::glx
