/// @file
/// Synthesis, the one orchestrator of the walk stages (docs/locomotion.md, "Pipeline"):
///
///     path -> sample_path_walk -> reflected_past -> synthesize_zigzag, add_zigzag  (trajectory)
///     captured pelvis -> pelvis_drive -> captured_past                             (trajectory)
///       -> run_cascade -> drop_start (the warm-up)                                 (cascade)
///       -> check_walk -> foot_lock -> check_walk                                   (cleanup)
///       -> walk_motion                                                             (motion)
#pragma once

#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/path.hpp"
#include "reference/locomotion/pelvis_drive.hpp"
#include "reference/locomotion/speed_law.hpp"
#include "reference/locomotion/zigzag.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

struct SynthesisOptions {
  double speed_m_s = 0;  ///< along a path, >= 0; 0: the model's mean training speed
  /// Initial states by eq. (16) from this clip's first frames (on the learned skeleton), no
  /// warm-up; null: zero states warmed up (warmup_frames).
  const GaitSignals* start_pose = nullptr;
  bool foot_lock = true;  ///< the foot-contact cleanup (foot_lock.hpp); false: the raw cascade
};

/// The cascade along an artificial smooth path X_bar (sample_path_walk at speed_m_s) from x0,
/// warmed up on `warmup` frames of its reflected past (reflected_past, at most N - 1), the
/// zig-zags added (add_zigzag: synthesize_zigzag at speed_m_s, or with kFreeResponse or a model
/// without trials free_zigzag from x0's preprocessing state); the warm-up dropped. The commanded
/// speed, not one measured on the path: the path's mean speed depends on all of it (chords are
/// shorter than arcs), and the walk's start would depend on where the path ends.
Walk walk_along_smooth_path(const LocomotionModel& model,
                            const PelvisTrajectory& smooth,
                            double speed_m_s,
                            const InitialStates& x0,
                            Eigen::Index warmup,
                            ZigzagOscillator oscillator = ZigzagOscillator::kSustained);

/// The cascade behind a pelvis trajectory (a capture's, pelvis_drive) from x0, warmed up on
/// `warmup` frames of its own past (captured_past, at most N - 1); the warm-up dropped.
Walk walk_from_pelvis(const LocomotionModel& model,
                      const PelvisTrajectory& pelvis,
                      const InitialStates& x0,
                      Eigen::Index warmup);

/// A walk along `path` (walk_along_smooth_path on sample_path_walk at the model's pelvis
/// height), checked by check_walk (the pelvis near the path) before and after the cleanup.
/// Throws std::runtime_error (one line) for a walk that diverges and std::invalid_argument for a
/// bad speed or path. `chosen`, when given, says how the speed was walked (choose_speed).
Motion synthesize_along_path(const LocomotionModel& model,
                             const Path& path,
                             const SynthesisOptions& options = {},
                             SpeedChoice* chosen = nullptr);

/// The paper's second mode: a captured pelvis trajectory (pelvis_drive: any skeleton, normalized
/// to the training's pelvis height) drives PS and S1..S5; checked and cleaned up as
/// synthesize_along_path (options.speed_m_s is not used: the capture sets its own).
Motion synthesize_from_pelvis(const LocomotionModel& model,
                              const PelvisDrive& pelvis,
                              const SynthesisOptions& options = {});

/// A capture replayed through the model: its own pelvis trajectory (model_signals) drives
/// walk_from_pelvis from zero initial states warmed up as behind a captured pelvis; neither
/// checked nor cleaned up. What `locoid eval`, the suite's locomotion cases and the tests compare
/// with the capture (`truth`, resampled).
struct Replay {
  GaitSignals signals;
  Motion truth;
  Walk walk;
};
Replay replay_capture(const LocomotionModel& model, const Capture& capture);

}  // namespace locoid
