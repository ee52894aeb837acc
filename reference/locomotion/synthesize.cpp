#include "reference/locomotion/synthesize.hpp"

#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/synthesis.hpp"

namespace locoid {
namespace {

// Zero states (the operating point) for PS and S1..S5 unless a start pose gives eq. (16) ones.
// Zero states are warmed up on the reflected start (one stride along a path, two behind a
// captured pelvis: pelvis_warmup_frames); eq. (16) states are for frame 0.
InitialStates initial_states(const LocomotionModel& model, const SynthesisOptions& options) {
  return options.start_pose ? start_pose_initial_states(model, *options.start_pose)
                            : zero_initial_states(model);
}

Eigen::Index warmup_frames(const LocomotionModel& model,
                           const SynthesisOptions& options,
                           WalkDriver driver) {
  if (options.start_pose) return 0;
  return driver == WalkDriver::kCapturedPelvis ? pelvis_warmup_frames(model) : stride_frames(model);
}

Motion clean_up(const LocomotionModel& model,
                Walk walk,
                const SynthesisOptions& options,
                WalkDriver driver) {
  if (options.foot_lock) {
    walk = foot_lock(model, walk);
    check_walk(model, walk, nullptr, driver);
  }
  return walk_motion(model, walk);
}

}  // namespace

Motion synthesize_along_path(const LocomotionModel& model,
                             const Path& path,
                             const SynthesisOptions& options) {
  const double speed = options.speed_m_s > 0 ? options.speed_m_s : model.mean_speed_m_s;
  const SmoothPath smooth =
      sample_path_walk(path, speed, model.frame_time_s, model.pelvis_height_m);
  InitialStates x0 = initial_states(model, options);
  // The zig-zag oscillator would stay at zero from a zero state: it starts from the training
  // trial nearest in speed.
  const auto pre = static_cast<std::size_t>(SubModelId::kPreprocessing);
  if (!options.start_pose) x0.x0[pre] = nearest_trial_initial_states(model, speed).x0[pre];
  const Walk walk = walk_along_smooth_path(model,
                                           smooth.points,
                                           smooth.heading_rad,
                                           x0,
                                           warmup_frames(model, options, WalkDriver::kPath));
  check_walk(model, walk, &smooth.points);
  return clean_up(model, walk, options, WalkDriver::kPath);
}

Motion synthesize_from_pelvis(const LocomotionModel& model,
                              const PelvisDrive& pelvis,
                              const SynthesisOptions& options) {
  const Walk walk = walk_from_pelvis(model,
                                     pelvis.position,
                                     pelvis.heading_rad,
                                     initial_states(model, options),
                                     warmup_frames(model, options, WalkDriver::kCapturedPelvis));
  check_walk(model, walk, nullptr, WalkDriver::kCapturedPelvis);
  return clean_up(model, walk, options, WalkDriver::kCapturedPelvis);
}

}  // namespace locoid
