/// @file
/// Procedural walks (synthetic/walker.hpp) as training captures for the locomotion tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference/locomotion/initial_states.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesize.hpp"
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

/// A walk along a straight line of length_m at speed_m_s, from the nearest trial's states warmed
/// up on one stride (as `locoid walk` starts), and the smooth path it walked.
struct LineWalk {
  PelvisTrajectory path;
  Walk walk;
};
inline LineWalk walk_line(const LocomotionModel& model,
                          double length_m,
                          double speed_m_s,
                          ZigzagOscillator oscillator = ZigzagOscillator::kSustained) {
  Path line;
  line.segments = {LineSegment{length_m}};
  LineWalk w;
  w.path = sample_path_walk(line, speed_m_s, model.frame_time_s, model.pelvis_height_m);
  w.walk = walk_along_smooth_path(model,
                                  w.path,
                                  speed_m_s,
                                  trial_initial_states(model, nearest_trial(model, speed_m_s)),
                                  stride_frames(model),
                                  oscillator);
  return w;
}

}  // namespace locoid::test
