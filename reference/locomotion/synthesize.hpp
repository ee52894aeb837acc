/// @file
/// The whole synthesis a user asks for (`locoid walk`, the suite's synthesis cases): a path or a
/// captured pelvis trajectory through the cascade, checked, the feet cleaned up, as a motion on
/// the learned skeleton.
#pragma once

#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/path.hpp"
#include "reference/locomotion/pelvis_drive.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

struct SynthesisOptions {
  double speed_m_s = 0;  ///< along a path; 0: the model's mean training speed
  /// Initial states by eq. (16) from this clip's first frames (on the learned skeleton); null:
  /// zero states warmed up (one stride along a path, two behind a captured pelvis:
  /// pelvis_warmup_frames), the zig-zag oscillator fitted to the training trial nearest in speed.
  const GaitSignals* start_pose = nullptr;
  bool foot_lock = true;  ///< the foot-contact cleanup (foot_lock.hpp); false: the raw cascade
};

/// A walk along `path` (walk_along_smooth_path on sample_path_walk at the model's pelvis
/// height), checked by check_walk (the pelvis within kPelvisPathToleranceM of the path) before
/// and after the cleanup. Throws std::runtime_error (one line) for a walk that diverges and
/// std::invalid_argument for a bad speed or path.
Motion synthesize_along_path(const LocomotionModel& model,
                             const Path& path,
                             const SynthesisOptions& options = {});

/// The paper's second mode: a captured pelvis trajectory (pelvis_drive: any skeleton, normalized
/// to the training's pelvis height) drives PS and S1..S5; checked and cleaned up as
/// synthesize_along_path (options.speed_m_s is not used: the capture sets its own).
Motion synthesize_from_pelvis(const LocomotionModel& model,
                              const PelvisDrive& pelvis,
                              const SynthesisOptions& options = {});

}  // namespace locoid
