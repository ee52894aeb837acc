/// @file
/// Synthesis speed of the locomotion model (the target: more than 1e5 frames per second): the
/// whole cascade (zig-zag model, PS, S1..S5 at the paper's orders) along a 1 km straight path,
/// from a model learned once from procedural trials. Counter "frames_per_second". Registered
/// statically (BENCHMARK), so the suite's main runs it with the other groups.
#include <benchmark/benchmark.h>

#include <vector>

#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/initial_states.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesize.hpp"
#include "synthetic/walker.hpp"

namespace locoid::bench {
namespace {

const LocomotionModel& procedural_model() {
  static const LocomotionModel model = [] {
    std::vector<Capture> captures;
    for (synthetic::WalkerParams p : synthetic::random_walker_params(8, 5)) {
      p.frame_time_s = 1.0 / 30.0;
      synthetic::WalkTrial t = synthetic::make_walk_trial(p);
      captures.push_back({"trial", t.skeleton, t.motion});
    }
    return learn_locomotion(captures, {});
  }();
  return model;
}

// Runs `synthesize(model, smooth path, x0)` along a 1 km line and counts its frames per second.
template <typename Synthesize>
void run_kilometre(benchmark::State& state, const InitialStates& x0, Synthesize synthesize) {
  const LocomotionModel& model = procedural_model();
  Path path;
  path.segments.push_back(LineSegment{1000.0});
  const PelvisTrajectory smooth =
      sample_path_walk(path, model.mean_speed_m_s, model.frame_time_s, model.pelvis_height_m);
  for (auto _ : state) {
    Walk w = synthesize(model, smooth, x0);
    benchmark::DoNotOptimize(w.chains[Chain::kLeftArm].data());
  }
  const double frames = static_cast<double>(smooth.frames());
  state.counters["frames"] = frames;
  state.counters["frames_per_second"] =
      benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}

// The cascade only (the signals of every joint), as a real-time controller would run it.
void BM_LocomotionCascade(benchmark::State& state) {
  run_kilometre(state,
                zero_initial_states(procedural_model()),
                [](const LocomotionModel& m, const PelvisTrajectory& p, const InitialStates& x0) {
                  return walk_along_smooth_path(m, p, m.mean_speed_m_s, x0, 0);
                });
}
BENCHMARK(BM_LocomotionCascade)->Unit(benchmark::kMillisecond);

// The cascade and the foot-contact cleanup, what `locoid walk` runs (issue 12 asks >= 1e5
// frames per second).
void BM_LocomotionCascadeFootLock(benchmark::State& state) {
  const LocomotionModel& model = procedural_model();
  run_kilometre(state,
                trial_initial_states(model, nearest_trial(model, model.mean_speed_m_s)),
                [](const LocomotionModel& m, const PelvisTrajectory& p, const InitialStates& x0) {
                  return foot_lock(m, walk_along_smooth_path(m, p, m.mean_speed_m_s, x0, 0));
                });
}
BENCHMARK(BM_LocomotionCascadeFootLock)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace locoid::bench
