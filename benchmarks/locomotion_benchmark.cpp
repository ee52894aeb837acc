/// @file
/// Synthesis speed of the locomotion model (the target: more than 1e5 frames per second): the
/// whole cascade (zig-zag model, PS, S1..S5 at the paper's orders) along a 1 km straight path,
/// from a model learned once from procedural trials. Counter "frames_per_second". Registered
/// statically (BENCHMARK), so the suite's main runs it with the other groups.
#include <benchmark/benchmark.h>

#include <vector>

#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesis.hpp"
#include "synthetic/walker.hpp"

namespace locoid::bench {
namespace {

const LocomotionModel& procedural_model() {
  static const LocomotionModel model = [] {
    std::vector<Capture> captures;
    for (WalkerParams p : random_walker_params(8, 5)) {
      p.frame_time_s = 1.0 / 30.0;
      WalkTrial t = make_walk_trial(p);
      captures.push_back({"trial", t.skeleton, t.motion});
    }
    return learn_locomotion(captures, {});
  }();
  return model;
}

// The cascade only (the signals of every joint), as a real-time controller would run it.
void BM_LocomotionCascade(benchmark::State& state) {
  const LocomotionModel& model = procedural_model();
  Path path;
  path.segments.push_back(LineSegment{1000.0});
  const SmoothPath smooth =
      sample_path_walk(path, model.mean_speed_m_s, model.frame_time_s, model.pelvis_height_m);
  InitialStates x0 = zero_initial_states(model);
  for (auto _ : state) {
    Walk w = walk_along_smooth_path(model, smooth.points, smooth.heading_rad, x0);
    benchmark::DoNotOptimize(w.chains[4].data());
  }
  const double frames = static_cast<double>(smooth.points.cols());
  state.counters["frames"] = frames;
  state.counters["frames_per_second"] =
      benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LocomotionCascade)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace locoid::bench
