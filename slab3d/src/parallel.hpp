// A minimal fork-join loop over independent items (planes, slabs). Each item writes only
// its own output slot, so results do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace strata::slab3d {

inline unsigned resolve_threads(unsigned requested) {
  if (requested != 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

/// Calls f(i, worker) for i in [0, count) on up to `threads` threads; worker in
/// [0, threads) names the thread making the call (0: the caller), for per-call scratch
/// space indexed by it. If calls throw, every item still runs and the exception of the
/// lowest failing index is rethrown (deterministic).
template <class F>
void parallel_for_workers(std::size_t count, unsigned threads, F&& f) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  auto worker = [&](std::size_t w) {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        f(i, w);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t helpers = std::min<std::size_t>(threads, count) > 0
                                  ? std::min<std::size_t>(threads, count) - 1
                                  : 0;
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  for (std::size_t k = 0; k < helpers; ++k) pool.emplace_back(worker, k + 1);
  worker(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Calls f(i) for i in [0, count) on up to `threads` threads, as parallel_for_workers.
template <class F>
void parallel_for(std::size_t count, unsigned threads, F&& f) {
  parallel_for_workers(count, threads, [&f](std::size_t i, std::size_t) { f(i); });
}

/// Progress over a fixed number of work units (planes, slabs), reported through the
/// user's callback one call at a time; once the callback returns false, stopped() is true
/// and the stages skip the items they have not started.
class ProgressMeter {
 public:
  using Callback = std::function<bool(double, const char*)>;
  ProgressMeter(const Callback& callback, std::size_t total_units)
      : callback_(callback), total_(std::max<std::size_t>(total_units, 1)) {}

  bool stopped() const { return stopped_.load(std::memory_order_relaxed); }

  /// One unit of `stage` is done.
  void step(const char* stage) {
    if (!callback_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = std::min(done_ + 1, total_);
    if (!stopped() && !callback_(static_cast<double>(done_) / static_cast<double>(total_), stage))
      stopped_.store(true, std::memory_order_relaxed);
  }

 private:
  const Callback& callback_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
  std::atomic<bool> stopped_{false};
};

}  // namespace strata::slab3d
