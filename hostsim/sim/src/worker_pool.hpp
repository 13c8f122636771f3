// A worker pool for independent jobs 0 .. n-1: each of the threads (the calling one among them) takes the
// next index when it is done with one, so uneven jobs keep every thread busy, and the results come back in
// index order, so they do not depend on the thread count. Private to hostsim/sim.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace srpctl::hostsim::detail {

/// {job(0), ..., job(n - 1)}, run on min(threads, n) threads (at least 1). The first exception a job
/// throws is rethrown once every thread has finished its current job; no job is started after it.
template <typename Job>
auto run_indexed(std::size_t n, int threads, const Job& job) -> std::vector<decltype(job(std::size_t{}))> {
  std::vector<decltype(job(std::size_t{}))> results(n);
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        results[i] = job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  const int count = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(1, n))));
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace srpctl::hostsim::detail
