// Jobs 0 .. n-1 on up to `threads` threads (the calling one and threads - 1 more).
#pragma once

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace htloops {

// Calls f(job, worker) for every job in [0, n), each once, on workers 0 .. threads - 1
// (worker 0 is the calling thread), taking jobs in turn; returns when all have ended and
// rethrows the first exception any job threw. The worker index is for per-worker scratch:
// results that must not depend on the thread count are to be indexed by job.
template <class F>
void parallel_for(int threads, size_t n, F&& f) {
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&](int t) {
    try {
      for (size_t i; (i = next.fetch_add(1)) < n;) f(i, t);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<size_t>(t) < n; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace htloops
