/// @file
/// Procedural walks (synthetic/walker.hpp) as training captures for the locomotion tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "synthetic/walker.hpp"

namespace locoid::test {

/// `count` trials of random_walker_params(count, seed), sampled every frame_time_s.
inline std::vector<Capture> procedural_captures(int count,
                                                std::uint64_t seed,
                                                double frame_time_s = 1.0 / 30.0) {
  std::vector<Capture> captures;
  for (synthetic::WalkerParams p : synthetic::random_walker_params(count, seed)) {
    p.frame_time_s = frame_time_s;
    synthetic::WalkTrial t = synthetic::make_walk_trial(p);
    captures.push_back({"trial " + std::to_string(captures.size()), t.skeleton, t.motion});
  }
  return captures;
}

}  // namespace locoid::test
