#include "platform/glx/drawable.h"

#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <new>

#include "framebuffer/draw_buffer.h"
#include "framebuffer/multisample.h"
#include "platform/glx/display.h"
#include "state/limits.h"

namespace utahgl::glx {
namespace {

std::mutex g_drawables_mutex;
std::vector<std::shared_ptr<GlxDrawable>> g_drawables;

constexpr int kBytesPerPixel = 4;

}  // namespace

GlxDrawable::~GlxDrawable() {
  release_image();
  if (gc_ && dpy) XFreeGC(dpy, gc_);
}

// Runs while XCloseDisplay can still send requests. The memory stays mapped:
// a context may go on drawing into it until released.
void GlxDrawable::detach() {
  if (gc_) XFreeGC(dpy, gc_);
  gc_ = nullptr;
  if (shm_attached_) XShmDetach(dpy, &shm_);
  shm_attached_ = false;
  dpy = nullptr;
  gone = true;
}

void GlxDrawable::release_image() {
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

void GlxDrawable::lay_out(uint8_t* data, int width, int height, ptrdiff_t row_bytes) {
  fb.width = width;
  fb.height = height;
  fb.color.format = config->buffer_format();
  // X images run top-down, GL's rows bottom-up (§4.3.2).
  fb.color.origin = data + (height - 1) * row_bytes;
  fb.color.row_stride = -row_bytes;
}

// Rows as long as the front's (the image's bytes_per_line), so that one
// offset addresses a pixel in either.
void GlxDrawable::make_back(int height) {
  fb.back = {};
  back_pixels_.clear();
  if (!has_back()) return;
  const ptrdiff_t row_bytes = -fb.color.row_stride;
  back_pixels_.assign(static_cast<size_t>(row_bytes) * static_cast<size_t>(height), 0);
  fb.back.format = fb.color.format;
  fb.back.origin = back_pixels_.data() + (height - 1) * row_bytes;
  fb.back.row_stride = -row_bytes;
}

bool GlxDrawable::shows_on_flush(GLenum draw_buffer) const {
  if (kind == Kind::kPbuffer) return false;
  return fb.back.origin == nullptr || names_front(draw_buffer);
}

void GlxDrawable::swap() {
  if (fb.back.origin == nullptr) return;
  swap_samples(fb);  // multisample: the back resolved, its samples the front's too
  const ptrdiff_t row_bytes = -fb.color.row_stride;
  const size_t bytes = static_cast<size_t>(row_bytes) * static_cast<size_t>(fb.height);
  std::memcpy(fb.color.origin - (fb.height - 1) * row_bytes, back_pixels_.data(), bytes);
}

bool GlxDrawable::make_shm_image(int width, int height) {
  DisplayInfo* info = display_info(dpy);
  if (!info->shm || kind != Kind::kWindow) return false;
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

bool GlxDrawable::make_image(int width, int height) {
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
void GlxDrawable::drop_buffers() {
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

bool GlxDrawable::allocate(int width, int height) {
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
bool GlxDrawable::geometry(int& width, int& height) {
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
bool GlxDrawable::present() {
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

bool GlxDrawable::follow_size() {
  if (gone || !dpy) return false;
  if (kind != Kind::kWindow) return true;
  int width = 0, height = 0;
  bool alive = false;
  if (!quietly(dpy, [&] { alive = geometry(width, height); }) || !alive) {
    gone = true;
    return false;
  }
  if (width == fb.width && height == fb.height) return true;
  return allocate(width, height);
}

void GlxDrawable::pull() {
  if (kind != Kind::kPixmap || gone || !dpy || !image_) return;
  quietly(dpy, [&] {
    XGetSubImage(dpy, xid, 0, 0, static_cast<unsigned>(fb.width), static_cast<unsigned>(fb.height),
                 AllPlanes, ZPixmap, image_, 0, 0);
  });
  broadcast_color(fb);  // multisample: every sample takes the pixmap's pixels
}

std::shared_ptr<GlxDrawable> find_drawable(Display* dpy, XID xid) {
  std::lock_guard lock(g_drawables_mutex);
  for (const auto& d : g_drawables)
    if (d->dpy == dpy && d->xid == xid) return d;
  return nullptr;
}

void add_drawable(const std::shared_ptr<GlxDrawable>& d) {
  std::lock_guard lock(g_drawables_mutex);
  g_drawables.push_back(d);
}

void remove_drawable(Display* dpy, XID xid) {
  std::lock_guard lock(g_drawables_mutex);
  std::erase_if(g_drawables, [&](const auto& d) { return d->dpy == dpy && d->xid == xid; });
}

void forget_drawables(Display* dpy) {
  std::lock_guard lock(g_drawables_mutex);
  for (const auto& d : g_drawables)
    if (d->dpy == dpy) d->detach();
  std::erase_if(g_drawables, [&](const auto& d) { return d->dpy == nullptr; });
}

}  // namespace utahgl::glx
