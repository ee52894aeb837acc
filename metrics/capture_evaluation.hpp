/// @file
/// A locomotion model judged on one held-out capture (`locoid eval`, the suite's locomotion
/// cases): the capture's own pelvis trajectory drives the model, and the synthesized motion is
/// scored against the capture beside two baselines (reference/locomotion/baselines.hpp) and the
/// capture's own footskate and gait metrics. Definitions of the scores: docs/locomotion_data.md.
#pragma once

#include <string>

#include "metrics/footskate.hpp"
#include "metrics/gait_metrics.hpp"
#include "metrics/motion_scores.hpp"
#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::metrics {

/// The scores of one motion against the captured truth.
struct MotionEvaluation {
  JointAngleError joint_angle;   ///< geodesic joint-angle error (motion_scores.hpp)
  double position_error_mm = 0;  ///< root-relative mean joint position error
  Footskate footskate;           ///< of this motion (footskate.hpp)
  /// Gait metrics of this motion (gait_metrics.hpp): the model's and the baselines' on the
  /// model's floor (LocomotionModel::floor_m), the capture's on its own (each foot's stance
  /// height).
  GaitMetrics gait;
};

struct CaptureEvaluation {
  std::string capture;                      ///< Capture::name
  int frames = 0;                           ///< of the capture
  double speed_m_s = 0;                     ///< mean horizontal speed of its smoothed pelvis path
  MotionEvaluation model;                   ///< the locomotion model driven by the pelvis (raw)
  MotionEvaluation model_foot_locked;       ///< the same after the foot-contact cleanup
  MotionEvaluation baseline_mean_pose;      ///< the training set's mean pose along the path
  MotionEvaluation baseline_nearest_trial;  ///< the training trial nearest in speed, in phase
  std::string nearest_trial;                ///< that trial's name
  Footskate captured_footskate;             ///< of the capture itself (the floor to aim at)
  GaitMetrics captured_gait;                ///< likewise
};

/// Evaluates `model` on `capture`: the capture's own pelvis drives the model from zero initial
/// states, warmed up on the pelvis's own past (replay_capture): no frame of the capture's joint
/// angles is given to the model or to the baselines. The model's walk is scored raw (the
/// cascade's output, the paper's) and after foot_lock (what `locoid walk` writes by default).
/// Throws std::invalid_argument when the capture does not fit the model's skeleton (the checks
/// of replay_capture and joint_angle_error).
CaptureEvaluation evaluate_capture(const LocomotionModel& model,
                                   const Capture& capture,
                                   const FootskateParams& params);

}  // namespace locoid::metrics
