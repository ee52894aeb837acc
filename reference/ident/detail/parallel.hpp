/// @file
/// A static split of independent items (experiments, chunks) between worker threads: the work of
/// the `threads` option of identify() and r_factor(). Item i goes to worker i mod workers, so the
/// assignment, and therefore every partial sum, is deterministic for a given thread count.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace locoid::detail {

/// The number of workers parallel_for uses: threads clamped to [1, count].
inline std::size_t worker_count(std::size_t count, int threads) {
  return std::clamp<std::size_t>(
      static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(count, 1));
}

/// Calls body(item, worker) for every item in [0, count), worker in [0, worker_count(...)); the
/// calling thread is worker 0. The first exception thrown by a body is rethrown after all
/// workers have finished.
template <typename Body>
void parallel_for(std::size_t count, int threads, const Body& body) {
  const std::size_t workers = worker_count(count, threads);
  std::vector<std::exception_ptr> errors(workers);
  const auto run = [&](std::size_t worker) {
    try {
      for (std::size_t i = worker; i < count; i += workers) body(i, worker);
    } catch (...) {
      errors[worker] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace locoid::detail
