/// @file
/// Wall-clock stage timing for IdentifyResult::seconds.
#pragma once

#include <chrono>

namespace locoid::detail {

class Stopwatch {
 public:
  /// Seconds since construction or the previous lap.
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace locoid::detail
