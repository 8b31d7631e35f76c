// Contexts, making them current, and showing what they drew (GLX 1.4 §3.3.7,
// §3.3.10, §3.3.11; GLX_ARB_create_context; the swap-interval extensions).
#include <X11/Xproto.h>  // first: glxproto.h uses its types

#include <GL/glxproto.h>

#include <algorithm>
#include <mutex>
#include <new>

#include "api/entry.h"
#include "platform/glx/context.h"
#include "platform/glx/display.h"
#include "state/attrib_groups.h"

namespace utahgl::glx {
namespace {

std::mutex g_contexts_mutex;
std::vector<std::unique_ptr<GlxContext>> g_contexts;

GlxContext* create(Display* dpy, const FBConfig& config, GLXContext share_list) {
  GlxContext* share = nullptr;
  if (share_list && !(share = live_context(share_list))) {
    glx_error(dpy, GLXBadContext, 0, X_GLXCreateContext);
    return nullptr;
  }
  auto c = std::make_unique<GlxContext>();
  c->dpy = dpy;
  c->config = &config;
  // §4.2.1, §4.3.2: a double-buffered context draws and reads BACK at first.
  c->gl.double_buffered = config.double_buffer;
  if (config.double_buffer) c->gl.color_buffer.draw_buffer = c->gl.read_buffer = GL_BACK;
  if (share) share_objects(share->gl, c->gl);
  std::lock_guard lock(g_contexts_mutex);
  g_contexts.push_back(std::move(c));
  return g_contexts.back().get();
}

void destroy(GlxContext* c) {
  std::lock_guard lock(g_contexts_mutex);
  std::erase_if(g_contexts, [&](const auto& p) { return p.get() == c; });
}

// The context stops being current to the calling thread (after an implicit
// glFlush, §3.3.7).
void release_current() {
  Current& cur = current();
  GlxContext* c = cur.context;
  if (!c) return;
  x11::detach(c->gl);
  c->draw.reset();
  c->read.reset();
  c->current = false;
  cur = Current{};
  set_current_context(nullptr);
  if (c->destroy_pending) destroy(c);
}

void bind(GlxContext& c, Display* dpy, GLXDrawable draw, GLXDrawable read,
          std::shared_ptr<GlxDrawable> d, std::shared_ptr<GlxDrawable> r) {
  c.draw = std::move(d);
  c.read = std::move(r);
  c.current = true;
  x11::attach(c.gl, c.draw.get(), c.read.get());
  current() = Current{&c, dpy, draw, read};
  set_current_context(&c.gl);
}

std::shared_ptr<GlxDrawable> ready(Display* dpy, GLXDrawable xid, GlxContext& c, int minor) {
  std::shared_ptr<GlxDrawable> d = drawable_for(dpy, xid, *c.config);
  if (!d) return nullptr;
  if (!x11::follow(c.gl, *d)) {
    if (d->gone)
      glx_error(dpy, GLXBadDrawable, xid, minor);
    else
      x_error(dpy, BadAlloc, xid, minor);
    return nullptr;
  }
  d->pull();
  return d;
}

Bool make_current(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx, int minor) {
  if (!dpy) return False;
  if (!ctx) {
    if (draw != None || read != None) return x_error(dpy, BadMatch, draw, minor), False;
    release_current();
    return True;
  }
  GlxContext* c = live_context(ctx);
  if (!c) return glx_error(dpy, GLXBadContext, 0, minor), False;
  if (c->current && current().context != c) return x_error(dpy, BadAccess, 0, minor), False;
  if (draw == None || read == None) return x_error(dpy, BadMatch, draw, minor), False;
  std::shared_ptr<GlxDrawable> d = ready(dpy, draw, *c, minor);
  std::shared_ptr<GlxDrawable> r = read == draw ? d : ready(dpy, read, *c, minor);
  if (!d || !r) return False;
  if (current().context != c)
    release_current();
  else if (c->draw != d && c->gl.flush_front)
    c->gl.flush_front();  // the implicit glFlush of the drawable left
  bind(*c, dpy, draw, read, std::move(d), std::move(r));
  return True;
}

// GLX_ARB_create_context: only GL 1.0 to 1.5, compatibility, can be had.
bool valid_context_attribs(Display* dpy, const int* attribs) {
  int major = 1, minor = 0, flags = 0;
  for (const int* p = attribs; p && p[0] != None; p += 2) {
    switch (p[0]) {
      case GLX_CONTEXT_MAJOR_VERSION_ARB: major = p[1]; break;
      case GLX_CONTEXT_MINOR_VERSION_ARB: minor = p[1]; break;
      case GLX_CONTEXT_FLAGS_ARB: flags = p[1]; break;
      case GLX_CONTEXT_PROFILE_MASK_ARB: break;  // ignored below version 3.2
      case GLX_RENDER_TYPE:
        if (p[1] != GLX_RGBA_TYPE)
          return x_error(dpy, BadValue, 0, X_GLXCreateContextAttribsARB), false;
        break;
      default: return x_error(dpy, BadValue, 0, X_GLXCreateContextAttribsARB), false;
    }
  }
  const int known_flags = GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
  if (flags & ~known_flags) return x_error(dpy, BadValue, 0, X_GLXCreateContextAttribsARB), false;
  // Forward compatibility means nothing before 3.0; versions past 1.5 are not offered.
  const bool offered = major == 1 && minor >= 0 && minor <= 5;
  if (!offered || (flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB))
    return x_error(dpy, BadMatch, 0, X_GLXCreateContextAttribsARB), false;
  return true;
}

std::shared_ptr<GlxDrawable> current_window() {
  const Current& cur = current();
  return cur.context && cur.context->draw && cur.context->draw->kind == GlxDrawable::Kind::kWindow
             ? cur.context->draw
             : nullptr;
}

}  // namespace

GlxContext* live_context(GLXContext ctx) {
  std::lock_guard lock(g_contexts_mutex);
  for (const auto& c : g_contexts)
    if (handle(c.get()) == ctx && !c->destroy_pending) return c.get();
  return nullptr;
}

Current& current() {
  thread_local Current t_current;
  return t_current;
}

}  // namespace utahgl::glx

using namespace utahgl;
using namespace utahgl::glx;

UTAHGL_EXPORT GLXContext glXCreateContext(Display* dpy, XVisualInfo* vis, GLXContext share_list,
                                          Bool) {
  DisplayInfo* info = display_info(dpy);
  if (!info) return nullptr;
  const FBConfig* config = vis ? info->for_visual(*vis) : nullptr;
  if (!config) return x_error(dpy, BadValue, vis ? vis->visualid : 0, X_GLXCreateContext), nullptr;
  return handle(create(dpy, *config, share_list));
}

UTAHGL_EXPORT GLXContext glXCreateNewContext(Display* dpy, GLXFBConfig config, int render_type,
                                             GLXContext share_list, Bool) {
  const DisplayInfo* info = display_info(dpy);
  if (!info) return nullptr;
  const FBConfig* c = info->find(config);
  if (!c) return glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreateNewContext), nullptr;
  if (render_type != GLX_RGBA_TYPE) {
    const int error = render_type == GLX_COLOR_INDEX_TYPE ? BadMatch : BadValue;
    return x_error(dpy, error, 0, X_GLXCreateNewContext), nullptr;
  }
  return handle(create(dpy, *c, share_list));
}

UTAHGL_EXPORT GLXContext glXCreateContextAttribsARB(Display* dpy, GLXFBConfig config,
                                                    GLXContext share_context, Bool,
                                                    const int* attribs) {
  const DisplayInfo* info = display_info(dpy);
  if (!info) return nullptr;
  const FBConfig* c = info->find(config);
  if (!c) return glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreateContextAttribsARB), nullptr;
  if (!valid_context_attribs(dpy, attribs)) return nullptr;
  return handle(create(dpy, *c, share_context));
}

// §3.3.7: a context current to a thread goes when it is released.
UTAHGL_EXPORT void glXDestroyContext(Display* dpy, GLXContext ctx) {
  GlxContext* c = live_context(ctx);
  if (!c) return glx_error(dpy, GLXBadContext, 0, X_GLXDestroyContext);
  if (c->current)
    c->destroy_pending = true;
  else
    destroy(c);
}

UTAHGL_EXPORT Bool glXMakeCurrent(Display* dpy, GLXDrawable drawable, GLXContext ctx) {
  return make_current(dpy, drawable, drawable, ctx, X_GLXMakeCurrent);
}

UTAHGL_EXPORT Bool glXMakeContextCurrent(Display* dpy, GLXDrawable draw, GLXDrawable read,
                                         GLXContext ctx) {
  return make_current(dpy, draw, read, ctx, X_GLXMakeContextCurrent);
}

UTAHGL_EXPORT GLXContext glXGetCurrentContext(void) { return handle(current().context); }
UTAHGL_EXPORT GLXDrawable glXGetCurrentDrawable(void) { return current().draw; }
UTAHGL_EXPORT GLXDrawable glXGetCurrentReadDrawable(void) { return current().read; }
UTAHGL_EXPORT Display* glXGetCurrentDisplay(void) { return current().dpy; }

// utahgl renders in the client: every context is direct.
UTAHGL_EXPORT Bool glXIsDirect(Display* dpy, GLXContext ctx) {
  if (live_context(ctx)) return True;
  glx_error(dpy, GLXBadContext, 0, X_GLXIsDirect);
  return False;
}

UTAHGL_EXPORT int glXQueryContext(Display* dpy, GLXContext ctx, int attribute, int* value) {
  const GlxContext* c = live_context(ctx);
  if (!c) return glx_error(dpy, GLXBadContext, 0, X_GLXQueryContext), GLX_BAD_CONTEXT;
  if (!value) return GLX_BAD_VALUE;
  switch (attribute) {
    case GLX_FBCONFIG_ID: *value = c->config->id; return Success;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_TYPE; return Success;
    case GLX_SCREEN: *value = c->config->screen; return Success;
    default: return GLX_BAD_ATTRIBUTE;
  }
}

// §3.3.10: after the implicit glFlush of a current context, the back buffer
// of a double-buffered window or pbuffer becomes the front, which a window
// shows; pixmaps and single-buffered drawables are left alone.
UTAHGL_EXPORT void glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
  std::shared_ptr<GlxDrawable> d = dpy ? find_drawable(dpy, drawable) : nullptr;
  if (!d || d->gone) return glx_error(dpy, GLXBadDrawable, drawable, X_GLXSwapBuffers);
  const Current& cur = current();
  if (cur.context && cur.context->draw == d && cur.context->gl.flush_front)
    cur.context->gl.flush_front();
  d->swap();
  if (d->kind != GlxDrawable::Kind::kWindow || !d->config->double_buffer) return;
  d->pace();
  if (!d->present()) return glx_error(dpy, GLXBadDrawable, drawable, X_GLXSwapBuffers);
  if (cur.context && cur.context->draw == d) x11::follow(cur.context->gl, *d);
}

// §3.3.7: the attribute groups of `mask`, as glPushAttrib names them, into a
// context no thread has current.
UTAHGL_EXPORT void glXCopyContext(Display* dpy, GLXContext src, GLXContext dst,
                                  unsigned long mask) {
  GlxContext* s = live_context(src);
  GlxContext* d = live_context(dst);
  if (!s || !d) return glx_error(dpy, GLXBadContext, 0, X_GLXCopyContext);
  if (d->current) return x_error(dpy, BadAccess, 0, X_GLXCopyContext);
  if (s->dpy != d->dpy || s->config->screen != d->config->screen)
    return x_error(dpy, BadMatch, 0, X_GLXCopyContext);
  if (current().context == s) glFlush();
  try {
    copy_attrib_groups(s->gl, d->gl, static_cast<GLbitfield>(mask));
  } catch (const std::bad_alloc&) {
    x_error(dpy, BadAlloc, 0, X_GLXCopyContext);
  }
}

UTAHGL_EXPORT void glXWaitGL(void) {
  if (current().context) glFinish();
}

// X's drawing is done once the server has answered; a pixmap's is then read.
UTAHGL_EXPORT void glXWaitX(void) {
  const Current& cur = current();
  if (!cur.context) return;
  XSync(cur.dpy, False);
  if (cur.context->draw) cur.context->draw->pull();
}

// GLX_EXT_swap_control.
UTAHGL_EXPORT void glXSwapIntervalEXT(Display* dpy, GLXDrawable drawable, int interval) {
  std::shared_ptr<GlxDrawable> d = dpy ? find_drawable(dpy, drawable) : nullptr;
  if (!d || d->kind != GlxDrawable::Kind::kWindow) return x_error(dpy, BadWindow, drawable, 0);
  if (interval < 0) return x_error(dpy, BadValue, drawable, 0);
  d->swap_interval = interval;
}

// GLX_MESA_swap_control and GLX_SGI_swap_control: the current window's.
UTAHGL_EXPORT int glXSwapIntervalMESA(unsigned int interval) {
  std::shared_ptr<GlxDrawable> d = current_window();
  if (!d) return GLX_BAD_CONTEXT;
  d->swap_interval = static_cast<int>(std::min(interval, 1000u));
  return 0;
}

UTAHGL_EXPORT int glXGetSwapIntervalMESA(void) {
  std::shared_ptr<GlxDrawable> d = current_window();
  return d ? d->swap_interval : 0;
}

UTAHGL_EXPORT int glXSwapIntervalSGI(int interval) {
  if (interval <= 0) return GLX_BAD_VALUE;
  std::shared_ptr<GlxDrawable> d = current_window();
  if (!d) return GLX_BAD_CONTEXT;
  d->swap_interval = std::min(interval, 1000);
  return 0;
}
