#include "platform/x11/surface.h"

#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <new>
#include <thread>

#include "framebuffer/draw_buffer.h"
#include "framebuffer/multisample.h"
#include "platform/x11/display.h"
#include "state/context.h"
#include "state/limits.h"

namespace utahgl::x11 {
namespace {

// Never destroyed (nor is what it holds): a library loaded with dlopen after a
// program registered its atexit handlers (waffle loads libGL/libEGL so for
// piglit) has its statics destroyed before those handlers, which still call in.
std::mutex& g_surfaces_mutex = *new std::mutex;
// Every surface made, for forget_surfaces.
std::vector<std::weak_ptr<Surface>>& g_surfaces = *new std::vector<std::weak_ptr<Surface>>;

constexpr int kBytesPerPixel = 4;

}  // namespace

Surface::~Surface() {
  release_image();
  if (gc_ && dpy) XFreeGC(dpy, gc_);
}

// Runs while XCloseDisplay can still send requests. The memory stays mapped:
// a context may go on drawing into it until released.
void Surface::detach() {
  if (gc_) XFreeGC(dpy, gc_);
  gc_ = nullptr;
  if (shm_attached_) XShmDetach(dpy, &shm_);
  shm_attached_ = false;
  dpy = nullptr;
  gone = true;
}

void Surface::release_image() {
  if (shm_attached_) {
    if (dpy) XShmDetach(dpy, &shm_);
    shm_attached_ = false;
  }
  if (shm_.shmaddr) {
    shmdt(shm_.shmaddr);
    shm_.shmaddr = nullptr;
  }
  if (image_) {
    image_->data = nullptr;  // the memory is ours, not Xlib's
    XDestroyImage(image_);
    image_ = nullptr;
  }
}

void Surface::lay_out(uint8_t* data, int width, int height, ptrdiff_t row_bytes) {
  fb.width = width;
  fb.height = height;
  fb.color.format = config->buffer_format();
  // X images run top-down, GL's rows bottom-up (§4.3.2).
  fb.color.origin = data + (height - 1) * row_bytes;
  fb.color.row_stride = -row_bytes;
}

// Rows as long as the front's (the image's bytes_per_line), so that one
// offset addresses a pixel in either.
void Surface::make_back(int height) {
  fb.back = {};
  back_pixels_.clear();
  if (!has_back()) return;
  const ptrdiff_t row_bytes = -fb.color.row_stride;
  back_pixels_.assign(static_cast<size_t>(row_bytes) * static_cast<size_t>(height), 0);
  fb.back.format = fb.color.format;
  fb.back.origin = back_pixels_.data() + (height - 1) * row_bytes;
  fb.back.row_stride = -row_bytes;
}

bool Surface::shows_on_flush(GLenum draw_buffer) const {
  if (kind == Kind::kPbuffer) return false;
  return fb.back.origin == nullptr || names_front(draw_buffer);
}

void Surface::swap() {
  if (fb.back.origin == nullptr) return;
  swap_samples(fb);  // multisample: the back resolved, its samples the front's too
  const ptrdiff_t row_bytes = -fb.color.row_stride;
  const size_t bytes = static_cast<size_t>(row_bytes) * static_cast<size_t>(fb.height);
  std::memcpy(fb.color.origin - (fb.height - 1) * row_bytes, back_pixels_.data(), bytes);
}

bool Surface::make_shm_image(int width, int height) {
  if (kind != Kind::kWindow) return false;
  DisplayInfo* info = display_info(dpy);
  if (!info || !info->shm) return false;
  image_ =
      XShmCreateImage(dpy, config->visual, static_cast<unsigned>(config->visual_depth), ZPixmap,
                      nullptr, &shm_, static_cast<unsigned>(width), static_cast<unsigned>(height));
  if (!image_) return false;
  const size_t bytes = static_cast<size_t>(image_->bytes_per_line) * static_cast<size_t>(height);
  shm_.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
  void* addr = shm_.shmid >= 0 ? shmat(shm_.shmid, nullptr, 0) : reinterpret_cast<void*>(-1);
  if (addr != reinterpret_cast<void*>(-1)) {
    shm_.shmaddr = image_->data = static_cast<char*>(addr);
    shm_.readOnly = False;
    // A remote server cannot attach: then never again on this display.
    shm_attached_ = quietly(dpy, [&] {
      XShmAttach(dpy, &shm_);
      XSync(dpy, False);
    });
    if (!shm_attached_) info->shm = false;
  }
  if (shm_.shmid >= 0) shmctl(shm_.shmid, IPC_RMID, nullptr);  // freed with the last detach
  if (!shm_attached_) {
    release_image();
    return false;
  }
  lay_out(reinterpret_cast<uint8_t*>(image_->data), width, height, image_->bytes_per_line);
  return true;
}

bool Surface::make_image(int width, int height) {
  const ptrdiff_t row_bytes = static_cast<ptrdiff_t>(width) * kBytesPerPixel;
  pixels_.assign(static_cast<size_t>(row_bytes) * static_cast<size_t>(height), 0);
  if (kind != Kind::kPbuffer) {
    image_ = XCreateImage(dpy, config->visual, static_cast<unsigned>(config->visual_depth), ZPixmap,
                          0, reinterpret_cast<char*>(pixels_.data()), static_cast<unsigned>(width),
                          static_cast<unsigned>(height), 32, static_cast<int>(row_bytes));
    if (!image_) return false;
  }
  lay_out(pixels_.data(), width, height, row_bytes);
  return true;
}

// No buffers: every command draws nothing until an allocation succeeds.
void Surface::drop_buffers() {
  release_image();
  pixels_.clear();
  back_pixels_.clear();
  fb.depth.data.clear();
  fb.stencil.data.clear();
  fb.accum.data.clear();
  fb.width = fb.height = 0;
  fb.color.origin = fb.back.origin = nullptr;
  allocate_samples(fb, 0);
}

bool Surface::allocate(int width, int height) {
  width = std::clamp(width, 1, kMaxFramebufferDim);
  height = std::clamp(height, 1, kMaxFramebufferDim);
  release_image();
  try {
    if (!make_shm_image(width, height) && !make_image(width, height)) {
      drop_buffers();
      return false;
    }
    make_back(height);
    const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
    fb.depth.bits = config->depth_size;
    if (fb.has_depth()) fb.depth.data.assign(pixels, fb.depth.max_value());
    fb.stencil.bits = stencil_storage_bits(config->stencil_size);
    if (fb.has_stencil()) fb.stencil.data.assign(pixels, 0);
    fb.accum.bits = accum_storage_bits(config->accum_size);
    if (fb.has_accum()) fb.accum.data.assign(4 * pixels, 0);
    allocate_samples(fb, config->samples);
  } catch (const std::bad_alloc&) {
    drop_buffers();
    return false;
  }
  return true;
}

// XGetGeometry, inside a quiet section (a round trip).
bool Surface::geometry(int& width, int& height) {
  ::Window root;
  int x, y;
  unsigned w = 0, h = 0, border, depth;
  if (!XGetGeometry(dpy, xid, &root, &x, &y, &w, &h, &border, &depth) || w == 0 || h == 0)
    return false;
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return true;
}

// The geometry request's round trip also tells that the server has read the
// image, and brings the errors of the requests before it to the quiet section.
bool Surface::present() {
  if (gone || !dpy || kind == Kind::kPbuffer || !image_) return !gone;
  resolve(&fb);  // multisample: the front shows its samples' average
  int width = 0, height = 0;
  bool alive = false;
  const bool quiet = quietly(dpy, [&] {
    if (!gc_) gc_ = XCreateGC(dpy, xid, 0, nullptr);
    const auto w = static_cast<unsigned>(fb.width), h = static_cast<unsigned>(fb.height);
    if (shm_attached_)
      XShmPutImage(dpy, xid, gc_, image_, 0, 0, 0, 0, w, h, False);
    else
      XPutImage(dpy, xid, gc_, image_, 0, 0, 0, 0, w, h);
    alive = geometry(width, height);
  });
  gone = !quiet || !alive;
  return !gone;
}

void Surface::pace() {
  if (swap_interval > 0) {
    const auto period = std::chrono::microseconds(1000000 * swap_interval / 60);
    std::this_thread::sleep_until(last_swap + period);
  }
  last_swap = std::chrono::steady_clock::now();
}

Surface::CopyResult Surface::copy_to(Pixmap target) {
  if (!dpy || gone || !config->visual || !fb.color.origin) return CopyResult::kBadPixmap;
  ::Window root;
  int x, y;
  unsigned w = 0, h = 0, border, depth = 0;
  Status st = 0;
  if (!quietly(dpy,
               [&] { st = XGetGeometry(dpy, target, &root, &x, &y, &w, &h, &border, &depth); }) ||
      !st)
    return CopyResult::kBadPixmap;
  if (static_cast<int>(depth) != config->visual_depth || static_cast<int>(w) != fb.width ||
      static_cast<int>(h) != fb.height)
    return CopyResult::kMismatch;
  const ColorBuffer& rendered = fb.back.origin ? fb.back : fb.color;  // the buffer drawn into
  const ptrdiff_t row_bytes = -rendered.row_stride;
  uint8_t* top = rendered.origin - (fb.height - 1) * row_bytes;  // X's rows run top-down
  XImage* image =
      XCreateImage(dpy, config->visual, static_cast<unsigned>(config->visual_depth), ZPixmap, 0,
                   reinterpret_cast<char*>(top), w, h, 32, static_cast<int>(row_bytes));
  if (!image) return CopyResult::kBadPixmap;
  const bool done = quietly(dpy, [&] {
    GC gc = XCreateGC(dpy, target, 0, nullptr);
    XPutImage(dpy, target, gc, image, 0, 0, 0, 0, w, h);
    XFreeGC(dpy, gc);
    XSync(dpy, False);
  });
  image->data = nullptr;  // the memory is the buffer's
  XDestroyImage(image);
  return done ? CopyResult::kDone : CopyResult::kBadPixmap;
}

bool Surface::follow_size() {
  if (kind != Kind::kWindow) return !gone;  // pbuffers (of no display, too) and pixmaps
  if (gone || !dpy) return false;
  int width = 0, height = 0;
  bool alive = false;
  if (!quietly(dpy, [&] { alive = geometry(width, height); }) || !alive) {
    gone = true;
    return false;
  }
  if (width == fb.width && height == fb.height) return true;
  return allocate(width, height);
}

void Surface::pull() {
  if (kind != Kind::kPixmap || gone || !dpy || !image_) return;
  quietly(dpy, [&] {
    XGetSubImage(dpy, xid, 0, 0, static_cast<unsigned>(fb.width), static_cast<unsigned>(fb.height),
                 AllPlanes, ZPixmap, image_, 0, 0);
  });
  broadcast_color(fb);  // multisample: every sample takes the pixmap's pixels
}

std::shared_ptr<Surface> make_surface(Display* dpy, XID xid, Surface::Kind kind,
                                      const FBConfig& config) {
  auto s = std::make_shared<Surface>();
  s->dpy = dpy;
  s->xid = xid;
  s->kind = kind;
  s->config = &config;
  std::lock_guard lock(g_surfaces_mutex);
  std::erase_if(g_surfaces, [](const auto& w) { return w.expired(); });
  g_surfaces.push_back(s);
  return s;
}

void forget_surfaces(Display* dpy) {
  std::lock_guard lock(g_surfaces_mutex);
  for (const auto& w : g_surfaces)
    if (auto s = w.lock(); s && s->dpy == dpy) s->detach();
}

void attach(Context& gl, Surface* draw, Surface* read) {
  gl.draw_framebuffer = draw ? &draw->fb : nullptr;
  gl.read_framebuffer = read ? &read->fb : nullptr;
  gl.flush_front = [&gl, draw] {
    if (draw && draw->shows_on_flush(gl.color_buffer.draw_buffer)) draw->present();
  };
  gl.follow_window = [&gl, draw] {
    if (draw) follow(gl, *draw);
  };
  gl.dirty = kDirtyAll;
  // §2.11.1: the viewport starts as the whole window when first made current.
  if (draw && !gl.viewport_initialized) {
    gl.transform.viewport = {0, 0, draw->fb.width, draw->fb.height};
    gl.scissor.scissor_box = gl.transform.viewport;  // §4.1.2: likewise
    gl.viewport_initialized = true;
  }
}

void detach(Context& gl) {
  if (gl.flush_front) gl.flush_front();
  gl.flush_front = nullptr;
  gl.follow_window = nullptr;
  gl.draw_framebuffer = gl.read_framebuffer = nullptr;
}

bool follow(Context& gl, Surface& s) {
  const int w = s.fb.width, h = s.fb.height;
  if (!s.follow_size()) return false;
  if (s.fb.width != w || s.fb.height != h) gl.dirty = kDirtyAll;
  return true;
}

}  // namespace utahgl::x11
