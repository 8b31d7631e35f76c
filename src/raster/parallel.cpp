#include "raster/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include <unistd.h>

namespace utahgl::raster {
namespace {

int configured_threads() {
  if (const char* s = std::getenv("UTAHGL_THREADS")) {
    const int n = std::atoi(s);
    if (n >= 1) return std::min(n, 64);
  }
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 64u));
}

// One job at a time: the workers wait for a new generation, run their part,
// and count down; the caller runs part 0 and waits for the count to reach 0.
class Workers {
 public:
  explicit Workers(int threads) : parts_(threads) {
    for (int i = 1; i < threads; ++i) threads_.emplace_back([this, i] { work(i); });
  }

  ~Workers() {
    stop_.store(true);
    generation_.fetch_add(1);
    generation_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  int parts() const { return parts_; }

  void run(void (*part)(const void*, int, int), const void* data) {
    std::unique_lock lock(busy_, std::try_to_lock);
    // A forked child has none of the workers: it rasterizes alone.
    if (!lock.owns_lock() || parts_ == 1 || getpid() != owner_) {
      for (int i = 0; i < parts_; ++i) part(data, i, parts_);
      return;
    }
    part_ = part;
    data_ = data;
    remaining_.store(parts_ - 1);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    part(data, 0, parts_);
    for (int left = remaining_.load(); left != 0; left = remaining_.load()) remaining_.wait(left);
  }

 private:
  void work(int index) {
    unsigned seen = 0;  // the generation at construction: no job is missed
    for (;;) {
      generation_.wait(seen);
      seen = generation_.load(std::memory_order_acquire);
      if (stop_.load()) return;
      part_(data_, index, parts_);
      if (remaining_.fetch_sub(1) == 1) remaining_.notify_one();
    }
  }

  const int parts_;
  const pid_t owner_ = getpid();
  std::vector<std::thread> threads_;
  std::mutex busy_;
  std::atomic<unsigned> generation_{0};
  std::atomic<int> remaining_{0};
  std::atomic<bool> stop_{false};
  void (*part_)(const void*, int, int) = nullptr;
  const void* data_ = nullptr;
};

Workers& workers() {
  static Workers w(configured_threads());
  return w;
}

}  // namespace

int raster_threads() { return workers().parts(); }

void run_parts(void (*part)(const void* data, int index, int parts), const void* data) {
  workers().run(part, data);
}

}  // namespace utahgl::raster
