#pragma once
// Independent items on worker threads, with results that do not depend on the thread count.
//
// parallel_for(count, threads, body) calls body(i) once for every i in [0, count), from up to
// `threads` threads (0: std::thread::hardware_concurrency()); item i must write only its own
// slot of the caller's output, so the outcome is the same as a serial loop in index order. The
// first exception (lowest item that failed) is rethrown after every thread has stopped; items
// not yet started are skipped once one has failed.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace standoff {

// The thread count a `threads` option means: 0 → the hardware's, otherwise itself (≥ 1).
inline int resolve_thread_count(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

template <class Body>
void parallel_for(std::size_t count, int threads, Body&& body) {
  const std::size_t workers =
      std::min(count, static_cast<std::size_t>(resolve_thread_count(threads)));
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::size_t failure_item = count;
  auto work = [&] {
    for (std::size_t i = next++; i < count && !failed; i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (i < failure_item) {
          failure_item = i;
          failure = std::current_exception();
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace standoff
