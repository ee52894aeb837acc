/// @file
/// Wall time since a moment, for the suite's per-run and per-case timings.
#pragma once

#include <chrono>

namespace locoid::suite {

/// Seconds of the steady clock since `start`.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace locoid::suite
