// Contexts (EGL 1.5 §3.7), surfaces (§3.5) and posting them (§3.10): the
// presentation path of platform/x11, as GLX uses it.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>

#include <algorithm>
#include <new>

#include "api/entry.h"
#include "platform/egl/face.h"
#include "platform/x11/display.h"
#include "state/limits.h"

namespace utahgl::egl {
namespace {

// EGL_KHR_create_context / §3.7.1: only OpenGL 1.0 to 1.5, compatibility, can
// be had. Errors as Mesa gives them: a version past 1.5, forward
// compatibility and robust access are EGL_BAD_MATCH; an unknown attribute,
// flag or profile bit is EGL_BAD_ATTRIBUTE. The profile is ignored below 3.2.
EGLint check_context_attribs(const EGLint* attribs) {
  EGLint major = 1, minor = 0, flags = 0, profile = EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
  bool robust = false;
  for (const EGLint* p = attribs; p && p[0] != EGL_NONE; p += 2) {
    switch (p[0]) {
      case EGL_CONTEXT_MAJOR_VERSION: major = p[1]; break;
      case EGL_CONTEXT_MINOR_VERSION: minor = p[1]; break;
      case EGL_CONTEXT_FLAGS_KHR: flags = p[1]; break;
      case EGL_CONTEXT_OPENGL_PROFILE_MASK: profile = p[1]; break;
      case EGL_CONTEXT_OPENGL_DEBUG: break;
      case EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE:
        if (p[1] == EGL_TRUE) flags |= EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR;
        break;
      case EGL_CONTEXT_OPENGL_ROBUST_ACCESS: robust = p[1] == EGL_TRUE; break;
      case EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY:
        if (p[1] != EGL_NO_RESET_NOTIFICATION && p[1] != EGL_LOSE_CONTEXT_ON_RESET)
          return EGL_BAD_ATTRIBUTE;
        if (p[1] == EGL_LOSE_CONTEXT_ON_RESET) robust = true;
        break;
      default: return EGL_BAD_ATTRIBUTE;
    }
  }
  const EGLint known_flags = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR |
                             EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR |
                             EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
  if (flags & ~known_flags) return EGL_BAD_ATTRIBUTE;
  const EGLint profiles =
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT | EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
  if (profile & ~profiles) return EGL_BAD_ATTRIBUTE;
  if (flags & EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR) robust = true;
  const bool offered = major == 1 && minor >= 0 && minor <= 5;
  if (!offered || (flags & EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR) || robust)
    return EGL_BAD_MATCH;
  return EGL_SUCCESS;
}

// §2.2: a context renders to surfaces whose buffers are laid out as its own.
bool compatible(const Config& a, const Config& b) {
  return a.fb.screen == b.fb.screen && a.fb.buffer_format() == b.fb.buffer_format() &&
         a.fb.depth_size == b.fb.depth_size && a.fb.stencil_size == b.fb.stencil_size &&
         a.fb.double_buffer == b.fb.double_buffer;
}

// The attributes eglCreate*Surface share (§3.5.1-3.5.4); EGLAttrib or EGLint.
struct SurfaceAttribs {
  EGLint width = 0, height = 0;
  bool largest = false;
};

template <typename A>
EGLint surface_attribs(const A* attribs, EGLint type, SurfaceAttribs& out) {
  for (const A* p = attribs; p && p[0] != EGL_NONE; p += 2) {
    const auto v = static_cast<EGLint>(p[1]);
    const bool pbuffer = type == EGL_PBUFFER_BIT;
    switch (static_cast<EGLint>(p[0])) {
      case EGL_RENDER_BUFFER:  // a request (§3.5.1): windows render to the back buffer
        if (type != EGL_WINDOW_BIT) return EGL_BAD_ATTRIBUTE;
        if (v != EGL_BACK_BUFFER && v != EGL_SINGLE_BUFFER) return EGL_BAD_ATTRIBUTE;
        break;
      case EGL_GL_COLORSPACE:
        if (v == EGL_GL_COLORSPACE_SRGB) return EGL_BAD_MATCH;  // no sRGB buffers
        if (v != EGL_GL_COLORSPACE_LINEAR) return EGL_BAD_ATTRIBUTE;
        break;
      case EGL_VG_ALPHA_FORMAT:
      case EGL_VG_COLORSPACE: break;  // OpenVG's: no effect on OpenGL
      case EGL_WIDTH:
      case EGL_HEIGHT:
        if (!pbuffer) return EGL_BAD_ATTRIBUTE;
        if (v < 0) return EGL_BAD_PARAMETER;
        (p[0] == EGL_WIDTH ? out.width : out.height) = v;
        break;
      case EGL_LARGEST_PBUFFER:
        if (!pbuffer) return EGL_BAD_ATTRIBUTE;
        out.largest = v != EGL_FALSE;
        break;
      case EGL_TEXTURE_FORMAT:
      case EGL_TEXTURE_TARGET:
        if (!pbuffer) return EGL_BAD_ATTRIBUTE;
        if (v != EGL_NO_TEXTURE) return EGL_BAD_MATCH;  // no config binds to textures
        break;
      case EGL_MIPMAP_TEXTURE:
        if (!pbuffer) return EGL_BAD_ATTRIBUTE;
        break;
      default: return EGL_BAD_ATTRIBUTE;
    }
  }
  return EGL_SUCCESS;
}

EGLSurface add_surface(EglDisplay& d, const Config& c, EGLint type,
                       std::shared_ptr<x11::Surface> s) {
  auto e = std::make_shared<EglSurface>();
  e->s = std::move(s);
  e->s->created = true;
  e->s->swap_interval = type == EGL_WINDOW_BIT ? 1 : 0;  // §3.10.3: 1 by default
  e->config = &c;
  e->type = type;
  d.surfaces.push_back(e);
  return succeed(static_cast<EGLSurface>(e.get()));
}

bool window_matches(const EglDisplay& d, const Config& c, ::Window w, bool& alive) {
  XWindowAttributes a{};
  Status st = 0;
  alive = x11::quietly(d.x, [&] { st = XGetWindowAttributes(d.x, w, &a); }) && st;
  ColorFormat f;
  return alive && a.screen == ScreenOfDisplay(d.x, c.fb.screen) &&
         x11::visual_format(d.x, a.visual, a.depth, f) && f == c.fb.format;
}

// §3.5.1: a native window of the display's screen with the config's visual layout.
template <typename A>
EGLSurface create_window(EGLDisplay dpy, EGLConfig config, ::Window win, const A* attribs) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_NO_SURFACE;
  const Config* c = d->find_config(config);
  if (!c) return fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  if (!(c->surface_type & EGL_WINDOW_BIT)) return fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
  SurfaceAttribs a;
  if (EGLint e = surface_attribs(attribs, EGL_WINDOW_BIT, a); e != EGL_SUCCESS)
    return fail(e, EGL_NO_SURFACE);
  if (!d->x || win == None) return fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
  bool alive = false;
  const bool fits = window_matches(*d, *c, win, alive);
  if (!alive) return fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
  if (!fits) return fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
  for (const auto& s : d->surfaces)  // §3.5.1: one surface per window
    if (s->type == EGL_WINDOW_BIT && s->s->xid == win && !s->s->gone)
      return fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
  return add_surface(*d, *c, EGL_WINDOW_BIT,
                     x11::make_surface(d->x, win, x11::Surface::Kind::kWindow, c->fb));
}

// §3.5.4: a native pixmap of the config's depth and screen.
template <typename A>
EGLSurface create_pixmap(EGLDisplay dpy, EGLConfig config, Pixmap pixmap, const A* attribs) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_NO_SURFACE;
  const Config* c = d->find_config(config);
  if (!c) return fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  if (!(c->surface_type & EGL_PIXMAP_BIT)) return fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
  SurfaceAttribs a;
  if (EGLint e = surface_attribs(attribs, EGL_PIXMAP_BIT, a); e != EGL_SUCCESS)
    return fail(e, EGL_NO_SURFACE);
  if (!d->x || pixmap == None) return fail(EGL_BAD_NATIVE_PIXMAP, EGL_NO_SURFACE);
  ::Window root;
  int x, y;
  unsigned w = 0, h = 0, border, depth = 0;
  Status st = 0;
  if (!x11::quietly(
          d->x, [&] { st = XGetGeometry(d->x, pixmap, &root, &x, &y, &w, &h, &border, &depth); }) ||
      !st)
    return fail(EGL_BAD_NATIVE_PIXMAP, EGL_NO_SURFACE);
  if (root != RootWindow(d->x, c->fb.screen) || static_cast<int>(depth) != c->fb.visual_depth)
    return fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
  for (const auto& s : d->surfaces)
    if (s->type == EGL_PIXMAP_BIT && s->s->xid == pixmap)
      return fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
  auto s = x11::make_surface(d->x, pixmap, x11::Surface::Kind::kPixmap, c->fb);
  if (!s->allocate(static_cast<int>(w), static_cast<int>(h)))
    return fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
  return add_surface(*d, *c, EGL_PIXMAP_BIT, std::move(s));
}

// What a surface's thread is doing with it: EGL_BAD_ACCESS when another
// thread has it current with another context (§3.7.3).
bool taken_elsewhere(const EglSurface* s, const EglContext* c) {
  return s && s->bound && s->bound != c;
}

// The surface made ready for a context: the window's size followed, the
// pixmap's contents pulled (X's drawing, GL sees it).
EGLint ready(EglContext& c, EglSurface& s) {
  if (!x11::follow(c.gl, *s.s)) return s.s->gone ? EGL_BAD_NATIVE_WINDOW : EGL_BAD_ALLOC;
  s.s->pull();
  return EGL_SUCCESS;
}

void bind_context(EglDisplay& d, const std::shared_ptr<EglContext>& c,
                  std::shared_ptr<EglSurface> draw, std::shared_ptr<EglSurface> read) {
  c->draw = std::move(draw);
  c->read = std::move(read);
  c->current = true;
  if (c->draw) c->draw->bound = c.get();
  if (c->read) c->read->bound = c.get();
  x11::attach(c->gl, c->draw ? c->draw->s.get() : nullptr, c->read ? c->read->s.get() : nullptr);
  ThreadState& t = thread_state();
  t.context = c;
  t.display = &d;
  set_current_context(&c->gl);
}

}  // namespace

void release_current() {
  ThreadState& t = thread_state();
  std::shared_ptr<EglContext> c = std::move(t.context);
  t.display = nullptr;
  if (!c) return;
  x11::detach(c->gl);
  if (c->draw) c->draw->bound = nullptr;
  if (c->read) c->read->bound = nullptr;
  c->draw.reset();
  c->read.reset();
  c->current = false;
  set_current_context(nullptr);
}

void drop_objects(EglDisplay& d) {
  d.contexts.clear();
  d.surfaces.clear();
  d.syncs.clear();
  d.configs.clear();  // handles of a terminated display are invalid (§3.2)
  if (d.owns_x && d.x) {
    // Surfaces still current keep drawing into memory; the display is gone for them.
    x11::forget_surfaces(d.x);
    XCloseDisplay(d.x);
  }
  d.x = nullptr;
  d.owns_x = false;
}

}  // namespace utahgl::egl

using namespace utahgl;
using namespace utahgl::egl;

UTAHGL_EXPORT EGLContext eglCreateContext(EGLDisplay dpy, EGLConfig config,
                                          EGLContext share_context, const EGLint* attrib_list) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_NO_CONTEXT;
  if (current_api() != EGL_OPENGL_API) return fail(EGL_BAD_MATCH, EGL_NO_CONTEXT);
  const Config* c = d->find_config(config);
  if (!c) return fail(EGL_BAD_CONFIG, EGL_NO_CONTEXT);
  std::shared_ptr<EglContext> share;
  if (share_context != EGL_NO_CONTEXT && !(share = d->find_context(share_context)))
    return fail(EGL_BAD_CONTEXT, EGL_NO_CONTEXT);
  if (EGLint e = check_context_attribs(attrib_list); e != EGL_SUCCESS)
    return fail(e, EGL_NO_CONTEXT);
  try {
    auto ctx = std::make_shared<EglContext>();
    ctx->display = d;
    ctx->config = c;
    // §4.2.1, §4.3.2: a context of a double-buffered configuration draws and reads BACK.
    ctx->gl.double_buffered = c->fb.double_buffer;
    if (c->fb.double_buffer) ctx->gl.color_buffer.draw_buffer = ctx->gl.read_buffer = GL_BACK;
    if (share) share_objects(share->gl, ctx->gl);
    d->contexts.push_back(ctx);
    return succeed(static_cast<EGLContext>(ctx.get()));
  } catch (const std::bad_alloc&) {
    return fail(EGL_BAD_ALLOC, EGL_NO_CONTEXT);
  }
}

// §3.7.2: a context current to a thread goes when it is released.
UTAHGL_EXPORT EGLBoolean eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!d->find_context(ctx)) return fail(EGL_BAD_CONTEXT, EGL_FALSE);
  std::erase_if(d->contexts, [&](const auto& c) { return c.get() == ctx; });
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read,
                                        EGLContext ctx) {
  std::lock_guard l(lock());
  EglDisplay* d = find_display(dpy);
  if (!d) return fail(EGL_BAD_DISPLAY, EGL_FALSE);
  const bool no_surfaces = draw == EGL_NO_SURFACE && read == EGL_NO_SURFACE;
  if (ctx == EGL_NO_CONTEXT) {
    // §3.7.3: releasing needs no surfaces; it works on a terminated display too.
    if (!no_surfaces) return fail(EGL_BAD_MATCH, EGL_FALSE);
    release_current();
    return succeed(EGL_TRUE);
  }
  if (!d->initialized) return fail(EGL_NOT_INITIALIZED, EGL_FALSE);
  std::shared_ptr<EglContext> c = d->find_context(ctx);
  if (!c) return fail(EGL_BAD_CONTEXT, EGL_FALSE);
  if ((draw == EGL_NO_SURFACE) != (read == EGL_NO_SURFACE)) return fail(EGL_BAD_MATCH, EGL_FALSE);
  std::shared_ptr<EglSurface> ds, rs;
  if (!no_surfaces) {  // else EGL_KHR_surfaceless_context
    ds = d->find_surface(draw);
    rs = read == draw ? ds : d->find_surface(read);
    if (!ds || !rs) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  }
  ThreadState& t = thread_state();
  if (c->current && t.context != c) return fail(EGL_BAD_ACCESS, EGL_FALSE);
  if (taken_elsewhere(ds.get(), t.context.get()) && taken_elsewhere(ds.get(), c.get()))
    return fail(EGL_BAD_ACCESS, EGL_FALSE);
  if (taken_elsewhere(rs.get(), t.context.get()) && taken_elsewhere(rs.get(), c.get()))
    return fail(EGL_BAD_ACCESS, EGL_FALSE);
  for (const EglSurface* s : {ds.get(), rs.get()})
    if (s && !compatible(*c->config, *s->config)) return fail(EGL_BAD_MATCH, EGL_FALSE);
  for (EglSurface* s : {ds.get(), rs.get()}) {
    if (!s) continue;
    if (const EGLint e = ready(*c, *s); e != EGL_SUCCESS) {
      const EGLint error = s->type == EGL_WINDOW_BIT ? e
                           : e == EGL_BAD_ALLOC      ? EGL_BAD_ALLOC
                                                     : EGL_BAD_NATIVE_PIXMAP;
      return fail(error, EGL_FALSE);
    }
  }
  if (t.context == c && c->draw != ds && c->gl.flush_front)
    c->gl.flush_front();  // the implicit glFlush of the surface left
  release_current();
  bind_context(*d, c, std::move(ds), std::move(rs));
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLContext eglGetCurrentContext(void) {
  return succeed(static_cast<EGLContext>(thread_state().context.get()));
}

UTAHGL_EXPORT EGLSurface eglGetCurrentSurface(EGLint readdraw) {
  const ThreadState& t = thread_state();
  if (readdraw != EGL_DRAW && readdraw != EGL_READ) return fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
  if (!t.context) return succeed(EGL_NO_SURFACE);
  return succeed(static_cast<EGLSurface>(readdraw == EGL_DRAW ? t.context->draw.get()
                                                              : t.context->read.get()));
}

UTAHGL_EXPORT EGLDisplay eglGetCurrentDisplay(void) {
  return succeed(handle(thread_state().display));
}

UTAHGL_EXPORT EGLBoolean eglQueryContext(EGLDisplay dpy, EGLContext ctx, EGLint attribute,
                                         EGLint* value) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  std::shared_ptr<EglContext> c = d->find_context(ctx);
  if (!c) return fail(EGL_BAD_CONTEXT, EGL_FALSE);
  EGLint v = 0;
  switch (attribute) {
    case EGL_CONFIG_ID: v = c->config->fb.id; break;
    case EGL_CONTEXT_CLIENT_TYPE: v = EGL_OPENGL_API; break;
    case EGL_CONTEXT_CLIENT_VERSION: v = 1; break;
    case EGL_RENDER_BUFFER:  // §3.7.4: the draw surface's, EGL_NONE without one
      v = !c->draw                          ? EGL_NONE
          : c->draw->type == EGL_PIXMAP_BIT ? EGL_SINGLE_BUFFER
                                            : EGL_BACK_BUFFER;
      break;
    default: return fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  }
  if (!value) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  *value = v;
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglReleaseThread(void) {
  std::lock_guard l(lock());
  release_current();
  thread_state() = ThreadState{};
  return EGL_TRUE;
}

// §3.8: rendering is complete when a command returns; glFinish shows a
// single-buffered surface.
UTAHGL_EXPORT EGLBoolean eglWaitClient(void) {
  std::lock_guard l(lock());
  const ThreadState& t = thread_state();
  if (!t.context) return succeed(EGL_TRUE);
  if (t.context->draw && t.context->draw->s->gone) return fail(EGL_BAD_CURRENT_SURFACE, EGL_FALSE);
  glFinish();
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglWaitGL(void) { return eglWaitClient(); }

// X's drawing is done once the server has answered; a pixmap's is then read.
UTAHGL_EXPORT EGLBoolean eglWaitNative(EGLint engine) {
  std::lock_guard l(lock());
  if (engine != EGL_CORE_NATIVE_ENGINE) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  const ThreadState& t = thread_state();
  if (!t.context) return succeed(EGL_TRUE);
  if (t.context->draw && t.context->draw->s->gone) return fail(EGL_BAD_CURRENT_SURFACE, EGL_FALSE);
  if (t.display && t.display->x) XSync(t.display->x, False);
  if (t.context->draw) t.context->draw->s->pull();
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLSurface eglCreateWindowSurface(EGLDisplay dpy, EGLConfig config,
                                                EGLNativeWindowType win,
                                                const EGLint* attrib_list) {
  return create_window(dpy, config, static_cast<::Window>(win), attrib_list);
}

// EGL_KHR_platform_x11: `native_window` points to the Window.
UTAHGL_EXPORT EGLSurface eglCreatePlatformWindowSurface(EGLDisplay dpy, EGLConfig config,
                                                        void* native_window,
                                                        const EGLAttrib* attrib_list) {
  const ::Window win = native_window ? *static_cast<const ::Window*>(native_window) : None;
  return create_window(dpy, config, win, attrib_list);
}

UTAHGL_EXPORT EGLSurface eglCreatePlatformWindowSurfaceEXT(EGLDisplay dpy, EGLConfig config,
                                                           void* native_window,
                                                           const EGLint* attrib_list) {
  const ::Window win = native_window ? *static_cast<const ::Window*>(native_window) : None;
  return create_window(dpy, config, win, attrib_list);
}

UTAHGL_EXPORT EGLSurface eglCreatePixmapSurface(EGLDisplay dpy, EGLConfig config,
                                                EGLNativePixmapType pixmap,
                                                const EGLint* attrib_list) {
  return create_pixmap(dpy, config, static_cast<Pixmap>(pixmap), attrib_list);
}

UTAHGL_EXPORT EGLSurface eglCreatePlatformPixmapSurface(EGLDisplay dpy, EGLConfig config,
                                                        void* native_pixmap,
                                                        const EGLAttrib* attrib_list) {
  const Pixmap p = native_pixmap ? *static_cast<const Pixmap*>(native_pixmap) : None;
  return create_pixmap(dpy, config, p, attrib_list);
}

UTAHGL_EXPORT EGLSurface eglCreatePlatformPixmapSurfaceEXT(EGLDisplay dpy, EGLConfig config,
                                                           void* native_pixmap,
                                                           const EGLint* attrib_list) {
  const Pixmap p = native_pixmap ? *static_cast<const Pixmap*>(native_pixmap) : None;
  return create_pixmap(dpy, config, p, attrib_list);
}

// §3.5.2: beyond the largest size, the largest when EGL_LARGEST_PBUFFER asks for it.
UTAHGL_EXPORT EGLSurface eglCreatePbufferSurface(EGLDisplay dpy, EGLConfig config,
                                                 const EGLint* attrib_list) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_NO_SURFACE;
  const Config* c = d->find_config(config);
  if (!c) return fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  if (!(c->surface_type & EGL_PBUFFER_BIT)) return fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
  SurfaceAttribs a;
  if (EGLint e = surface_attribs(attrib_list, EGL_PBUFFER_BIT, a); e != EGL_SUCCESS)
    return fail(e, EGL_NO_SURFACE);
  if (a.width > kMaxFramebufferDim || a.height > kMaxFramebufferDim) {
    if (!a.largest) return fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
    a.width = std::min(a.width, kMaxFramebufferDim);
    a.height = std::min(a.height, kMaxFramebufferDim);
  }
  const XID xid = d->x ? XAllocID(d->x) : None;
  auto s = x11::make_surface(d->x, xid, x11::Surface::Kind::kPbuffer, c->fb);
  s->largest_pbuffer = a.largest;
  s->pbuffer_width = a.width;
  s->pbuffer_height = a.height;
  if (!s->allocate(a.width, a.height)) return fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
  return add_surface(*d, *c, EGL_PBUFFER_BIT, std::move(s));
}

// §3.5.3: only OpenVG images are client buffers, and OpenVG is not offered.
UTAHGL_EXPORT EGLSurface eglCreatePbufferFromClientBuffer(EGLDisplay dpy, EGLenum, EGLClientBuffer,
                                                          EGLConfig, const EGLint*) {
  std::lock_guard l(lock());
  if (!initialized_display(dpy)) return EGL_NO_SURFACE;
  return fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
}

// §3.5.5: a surface current to a thread goes when it is released.
UTAHGL_EXPORT EGLBoolean eglDestroySurface(EGLDisplay dpy, EGLSurface surface) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  if (!d->find_surface(surface)) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  std::erase_if(d->surfaces, [&](const auto& s) { return s.get() == surface; });
  return succeed(EGL_TRUE);
}

UTAHGL_EXPORT EGLBoolean eglQuerySurface(EGLDisplay dpy, EGLSurface surface, EGLint attribute,
                                         EGLint* value) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  std::shared_ptr<EglSurface> s = d->find_surface(surface);
  if (!s) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  const x11::Surface& x = *s->s;
  const bool pbuffer = s->type == EGL_PBUFFER_BIT;
  EGLint v = 0;
  switch (attribute) {
    case EGL_CONFIG_ID: v = s->config->fb.id; break;
    case EGL_WIDTH: v = pbuffer ? x.pbuffer_width : x.fb.width; break;
    case EGL_HEIGHT: v = pbuffer ? x.pbuffer_height : x.fb.height; break;
    case EGL_LARGEST_PBUFFER:
      if (!pbuffer) return succeed(EGL_TRUE);  // §3.5.6: value left alone
      v = x.largest_pbuffer ? EGL_TRUE : EGL_FALSE;
      break;
    case EGL_TEXTURE_FORMAT:
    case EGL_TEXTURE_TARGET:
      if (!pbuffer) return succeed(EGL_TRUE);
      v = EGL_NO_TEXTURE;
      break;
    case EGL_MIPMAP_TEXTURE:
    case EGL_MIPMAP_LEVEL:
      if (!pbuffer) return succeed(EGL_TRUE);
      v = 0;
      break;
    case EGL_RENDER_BUFFER:
      v = s->type == EGL_PIXMAP_BIT ? EGL_SINGLE_BUFFER : EGL_BACK_BUFFER;
      break;
    case EGL_SWAP_BEHAVIOR: v = s->swap_behavior; break;
    case EGL_MULTISAMPLE_RESOLVE: v = EGL_MULTISAMPLE_RESOLVE_DEFAULT; break;
    case EGL_HORIZONTAL_RESOLUTION:
    case EGL_VERTICAL_RESOLUTION:
    case EGL_PIXEL_ASPECT_RATIO: v = EGL_UNKNOWN; break;
    case EGL_GL_COLORSPACE: v = EGL_GL_COLORSPACE_LINEAR; break;
    case EGL_VG_ALPHA_FORMAT: v = EGL_VG_ALPHA_FORMAT_NONPRE; break;
    case EGL_VG_COLORSPACE: v = EGL_VG_COLORSPACE_sRGB; break;
    default: return fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  }
  if (!value) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  *value = v;
  return succeed(EGL_TRUE);
}

// §3.5.6: the back buffer is kept at a swap (the presentation path copies
// it), so both swap behaviours hold where the configuration says so.
UTAHGL_EXPORT EGLBoolean eglSurfaceAttrib(EGLDisplay dpy, EGLSurface surface, EGLint attribute,
                                          EGLint value) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  std::shared_ptr<EglSurface> s = d->find_surface(surface);
  if (!s) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  switch (attribute) {
    case EGL_MIPMAP_LEVEL: return succeed(EGL_TRUE);  // no effect without texture binding
    case EGL_SWAP_BEHAVIOR:
      if (value != EGL_BUFFER_PRESERVED && value != EGL_BUFFER_DESTROYED)
        return fail(EGL_BAD_PARAMETER, EGL_FALSE);
      if (value == EGL_BUFFER_PRESERVED &&
          !(s->config->surface_type & EGL_SWAP_BEHAVIOR_PRESERVED_BIT))
        return fail(EGL_BAD_MATCH, EGL_FALSE);
      s->swap_behavior = value;
      return succeed(EGL_TRUE);
    case EGL_MULTISAMPLE_RESOLVE:
      if (value == EGL_MULTISAMPLE_RESOLVE_BOX) return fail(EGL_BAD_MATCH, EGL_FALSE);
      if (value != EGL_MULTISAMPLE_RESOLVE_DEFAULT) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
      return succeed(EGL_TRUE);
    default: return fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  }
}

// §3.6.1: no configuration binds to textures, so no surface has a texture format.
UTAHGL_EXPORT EGLBoolean eglBindTexImage(EGLDisplay dpy, EGLSurface surface, EGLint buffer) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  std::shared_ptr<EglSurface> s = d->find_surface(surface);
  if (!s || s->type != EGL_PBUFFER_BIT) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  if (buffer != EGL_BACK_BUFFER) return fail(EGL_BAD_PARAMETER, EGL_FALSE);
  return fail(EGL_BAD_MATCH, EGL_FALSE);
}

UTAHGL_EXPORT EGLBoolean eglReleaseTexImage(EGLDisplay dpy, EGLSurface surface, EGLint buffer) {
  return eglBindTexImage(dpy, surface, buffer);
}

// §3.10.1: after the implicit glFlush, the back buffer of a window becomes
// what it shows; pixmaps and pbuffers are left alone.
UTAHGL_EXPORT EGLBoolean eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
  std::unique_lock l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  std::shared_ptr<EglSurface> s = d->find_surface(surface);
  if (!s) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  const ThreadState& t = thread_state();
  if (!t.context || t.context->draw != s) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  if (t.context->gl.flush_front) t.context->gl.flush_front();
  if (s->type != EGL_WINDOW_BIT) return succeed(EGL_TRUE);
  if (s->s->gone) return fail(EGL_BAD_NATIVE_WINDOW, EGL_FALSE);
  s->s->swap();
  l.unlock();  // the swap interval's wait holds no lock
  s->s->pace();
  l.lock();
  if (!s->s->present()) return fail(EGL_BAD_NATIVE_WINDOW, EGL_FALSE);
  if (t.context && t.context->draw == s) x11::follow(t.context->gl, *s->s);
  return succeed(EGL_TRUE);
}

// §3.10.3: the current context's draw surface, clamped to the configuration's range.
UTAHGL_EXPORT EGLBoolean eglSwapInterval(EGLDisplay dpy, EGLint interval) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  const ThreadState& t = thread_state();
  if (!t.context || t.display != d) return fail(EGL_BAD_CONTEXT, EGL_FALSE);
  if (!t.context->draw) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  t.context->draw->s->swap_interval = std::clamp(interval, 0, kMaxSwapInterval);
  return succeed(EGL_TRUE);
}

// §3.10.2: the colour buffer onto a native pixmap of the surface's size and depth.
UTAHGL_EXPORT EGLBoolean eglCopyBuffers(EGLDisplay dpy, EGLSurface surface,
                                        EGLNativePixmapType target) {
  std::lock_guard l(lock());
  EglDisplay* d = initialized_display(dpy);
  if (!d) return EGL_FALSE;
  std::shared_ptr<EglSurface> s = d->find_surface(surface);
  if (!s) return fail(EGL_BAD_SURFACE, EGL_FALSE);
  if (!d->x) return fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE);
  const ThreadState& t = thread_state();
  if (t.context && t.context->draw == s) glFinish();
  switch (s->s->copy_to(static_cast<Pixmap>(target))) {
    case x11::Surface::CopyResult::kDone: return succeed(EGL_TRUE);
    case x11::Surface::CopyResult::kMismatch: return fail(EGL_BAD_MATCH, EGL_FALSE);
    default: return fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE);
  }
}
