#pragma once
// The planner's one way to use all cores: independent jobs by index.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace imucal {

/// Calls f(0) .. f(n - 1), each index exactly once, on all cores (on this thread alone
/// when `serial`). Jobs write their results by index, so the outcome does not depend on
/// the number of threads or their scheduling. A job that throws (std::bad_alloc, ...)
/// stops the jobs not yet begun, and the first exception thrown is rethrown here once
/// every thread has ended.
template <typename F>
void parallelFor(std::size_t n, bool serial, F&& f) {
  const std::size_t cores = serial ? 1 : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::max<std::size_t>(1, std::min(cores, n));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  const auto work = [&] {
    try {
      for (std::size_t i = next++; i < n; i = next++) f(i);
    } catch (...) {
      next = n;  // no new jobs
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  try {
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  } catch (...) {  // no thread to be had: the rest on this one
  }
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace imucal
