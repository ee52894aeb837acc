#include "reference/locomotion/synthesize.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/initial_states.hpp"
#include "reference/locomotion/model_signals.hpp"
#include "reference/locomotion/path_walk.hpp"
#include "reference/locomotion/speed_law.hpp"
#include "reference/locomotion/walk_check.hpp"
#include "reference/locomotion/warmup_past.hpp"

namespace locoid {
namespace {

// A warm-up of at most N - 1 frames (frame 0 must stay).
Eigen::Index capped(Eigen::Index warmup, const PelvisTrajectory& t) {
  return std::max<Eigen::Index>(0, std::min(warmup, t.frames() - 1));
}

InitialStates initial_states(const LocomotionModel& model, const SynthesisOptions& options) {
  return options.start_pose ? start_pose_initial_states(model, *options.start_pose)
                            : zero_initial_states(model);
}

Eigen::Index warmup(const LocomotionModel& model,
                    const SynthesisOptions& options,
                    WalkDriver driver) {
  return options.start_pose ? 0 : warmup_frames(model, driver);
}

// The walk checked, cleaned up (foot_lock, its contact speeds relative to walking_speed_m_s)
// and checked again, as a motion.
Motion finish(const LocomotionModel& model,
              Walk walk,
              const Eigen::Matrix3Xd* smooth_path,
              double walking_speed_m_s,
              const SynthesisOptions& options,
              WalkDriver driver) {
  const TrainingRanges ranges = training_ranges(model);
  check_walk(model, ranges, walk, smooth_path, driver);
  if (options.foot_lock) {
    walk = foot_lock(model, ranges, walk, walking_speed_m_s);
    check_walk(model, ranges, walk, nullptr, driver);
  }
  return walk_motion(model, walk);
}

}  // namespace

Walk walk_along_smooth_path(const LocomotionModel& model,
                            const PelvisTrajectory& smooth,
                            double speed,
                            const InitialStates& x0,
                            Eigen::Index warmup,
                            ZigzagOscillator oscillator) {
  check_initial_states(model, x0);
  check_trajectory(smooth, "walk");
  const Eigen::Index k = capped(warmup, smooth);
  const PelvisTrajectory past =
      k > 0 ? reflected_past(smooth.position, smooth.heading_rad, k) : smooth;
  const Eigen::Matrix3Xd zigzag =
      oscillator == ZigzagOscillator::kSustained && speed > 0 && !model.trials.empty()
          ? synthesize_zigzag(model, speed, past.frames(), model.tuning.oscillator)
          : free_zigzag(
                model, x0.x0[static_cast<std::size_t>(SubModelId::kPreprocessing)], past.frames());
  return drop_start(run_cascade(model, add_zigzag(past, zigzag), x0), k);
}

Walk walk_from_pelvis(const LocomotionModel& model,
                      const PelvisTrajectory& pelvis,
                      const InitialStates& x0,
                      Eigen::Index warmup) {
  check_trajectory(pelvis, "walk");
  const Eigen::Index k = capped(warmup, pelvis);
  const PelvisTrajectory past = k > 0 ? captured_past(pelvis.position,
                                                      pelvis.heading_rad,
                                                      k,
                                                      model.frame_time_s,
                                                      stride_frames(model),
                                                      model.tuning.warmup)
                                      : pelvis;
  return drop_start(run_cascade(model, past, x0), k);
}

Motion synthesize_along_path(const LocomotionModel& model,
                             const Path& path,
                             const SynthesisOptions& options,
                             SpeedChoice* chosen) {
  if (!(std::isfinite(options.speed_m_s) && options.speed_m_s >= 0))
    throw std::invalid_argument("walk: --speed: expected a speed > 0 m/s (0: the training mean " +
                                std::to_string(model.mean_speed_m_s) + " m/s), got " +
                                std::to_string(options.speed_m_s));
  const double asked = options.speed_m_s > 0 ? options.speed_m_s : model.mean_speed_m_s;
  const auto walk_at = [&](const Path& along, double speed) {
    const PelvisTrajectory smooth =
        sample_path_walk(along, speed, model.frame_time_s, model.pelvis_height_m);
    const Walk walk = walk_along_smooth_path(model,
                                             smooth,
                                             speed,
                                             initial_states(model, options),
                                             warmup(model, options, WalkDriver::kPath));
    return finish(model, walk, &smooth.position, speed, options, WalkDriver::kPath);
  };
  // The cascade's own walk where it walks at that speed, else the walk at another speed (the
  // range's edge beyond it, the training mean within it) played at the asked one
  // (choose_speed). Whether it walks is asked of a straight probe of kSpeedProbeS, not of this
  // path, so that the choice, and with it the walk's first frames, does not depend on where the
  // path ends.
  const SpeedChoice choice = choose_speed(model, asked, [&](double speed) {
    try {
      const Path probe{{}, {LineSegment{speed * kSpeedProbeS}}};
      return is_walking(model, walk_at(probe, speed), speed);
    } catch (const std::runtime_error&) {
      return false;  // the probe was refused (it left the training's joint ranges)
    }
  });
  if (chosen) *chosen = choice;
  return play_at_speed(model, walk_at(path, choice.plan.cascade_speed_m_s), choice.plan);
}

Motion synthesize_from_pelvis(const LocomotionModel& model,
                              const PelvisDrive& pelvis,
                              const SynthesisOptions& options) {
  const Walk walk = walk_from_pelvis(model,
                                     pelvis.trajectory,
                                     initial_states(model, options),
                                     warmup(model, options, WalkDriver::kCapturedPelvis));
  // A captured pelvis is cleaned up as a whole, at its mean speed (a replay is judged whole).
  const double speed = mean_horizontal_speed(walk.pelvis_position, model.frame_time_s);
  return finish(model, walk, nullptr, speed, options, WalkDriver::kCapturedPelvis);
}

Replay replay_capture(const LocomotionModel& model, const Capture& capture) {
  Replay r;
  r.signals = model_signals(model, capture, &r.truth);
  r.walk = walk_from_pelvis(model,
                            {r.signals.pelvis_position, r.signals.path.heading_rad},
                            zero_initial_states(model),
                            warmup_frames(model, WalkDriver::kCapturedPelvis));
  return r;
}

}  // namespace locoid
