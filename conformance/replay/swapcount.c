// libreplay-swapcount.so, preloaded (LD_PRELOAD) into a program to count its frames: every
// glXSwapBuffers and eglSwapBuffers is counted, with the times of the first and the last, in
// the file named by REPLAY_SWAPS (three 64-bit integers: swaps, first and last in ns of
// CLOCK_MONOTONIC), mapped so that a program killed by a signal leaves its count behind.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static int64_t *counts;  // swaps, first, last; NULL without REPLAY_SWAPS

__attribute__((constructor)) static void open_counts(void) {
  const char *path = getenv("REPLAY_SWAPS");
  if (!path) return;
  // Every process of the run maps the same file (the harness removes it before): the wrappers
  // (timeout, apitrace) and the helpers a program starts map it too but never swap.
  int fd = open(path, O_RDWR | O_CREAT, 0644);
  if (fd < 0) return;
  struct stat st;
  if (fstat(fd, &st) == 0 &&
      (st.st_size >= (off_t)(3 * sizeof(int64_t)) || ftruncate(fd, 3 * sizeof(int64_t)) == 0)) {
    void *map = mmap(NULL, 3 * sizeof(int64_t), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (map != MAP_FAILED) counts = map;
  }
  close(fd);
}

static void count_swap(void) {
  if (!counts) return;
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  int64_t ns = (int64_t)now.tv_sec * 1000000000 + now.tv_nsec;
  if (counts[0]++ == 0) counts[1] = ns;
  counts[2] = ns;
}

// The real functions by name from the next library (libGL, libEGL): no GL headers needed.
typedef void (*glx_swap)(void *, unsigned long);
typedef unsigned (*egl_swap)(void *, void *);

void glXSwapBuffers(void *dpy, unsigned long drawable) {
  static glx_swap real;
  if (!real) real = (glx_swap)dlsym(RTLD_NEXT, "glXSwapBuffers");
  count_swap();
  if (real) real(dpy, drawable);
}

unsigned eglSwapBuffers(void *dpy, void *surface) {
  static egl_swap real;
  if (!real) real = (egl_swap)dlsym(RTLD_NEXT, "eglSwapBuffers");
  count_swap();
  return real ? real(dpy, surface) : 0;
}
