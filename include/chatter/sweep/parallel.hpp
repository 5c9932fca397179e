#pragma once
// Deterministic parallel execution: work items 0..n-1 are handed out to threads
// through an atomic counter; each item writes only its own result slot, so the
// output is bit-identical for any number of threads.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/sweep/thread_caches.hpp"

namespace chatter {

// Threads to use: `requested` if positive, else all the hardware offers.
inline unsigned thread_count(int requested) {
  if (requested > 0) return static_cast<unsigned>(requested);
  return std::max(1U, std::thread::hardware_concurrency());
}

// A broken contract met by one item of a sweep: the item's own message, and which item it was
// (so that a caller can name the grid point in its own terms).
class item_error : public error {
 public:
  item_error(std::int64_t index, const std::string& message) : error(message), index_(index) {}
  std::int64_t index() const { return index_; }

 private:
  std::int64_t index_;
};

// Calls work(i) for every item i that claim() hands out (claim returns a negative number when
// none is left) on `threads` threads; after each item, progress(done) with done = 1, 2, ... in
// order (serialised). The first exception thrown by any item is rethrown here once all threads
// have stopped.
template <class Claim, class Work, class Progress>
void parallel_claims(unsigned threads, Claim&& claim, Work&& work, Progress&& progress) {
  std::int64_t done = 0;  // guarded
  std::mutex guard;
  std::exception_ptr failure;
  bool stop = false;  // guarded: an item failed
  auto worker = [&] {
    for (;;) {
      {
        const std::lock_guard<std::mutex> lock(guard);
        if (stop) return;
      }
      const std::int64_t i = claim();
      if (i < 0) return;
      try {
        work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(guard);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
      // Counted under the lock, so that progress sees 1, 2, ... in order.
      const std::lock_guard<std::mutex> lock(guard);
      progress(++done);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    pool.emplace_back([&] {
      worker();
      release_thread_caches();
    });
  }
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// Calls work(i) for every i in [0, n) on `threads` threads, as parallel_claims.
template <class Work, class Progress>
void parallel_for(std::int64_t n, unsigned threads, Work&& work, Progress&& progress) {
  std::atomic<std::int64_t> next{0};
  const unsigned count = static_cast<unsigned>(std::min<std::int64_t>(threads, std::max<std::int64_t>(n, 1)));
  parallel_claims(
      count,
      [&]() -> std::int64_t {
        const std::int64_t i = next.fetch_add(1);
        return i < n ? i : -1;
      },
      work, progress);
}

}  // namespace chatter
