#include "metrics/capture_evaluation.hpp"

#include "reference/locomotion/baselines.hpp"
#include "reference/locomotion/foot_lock.hpp"
#include "reference/locomotion/synthesize.hpp"

namespace locoid::metrics {
namespace {

MotionEvaluation evaluate_motion(const LocomotionModel& model,
                                 const Motion& truth,
                                 const Motion& estimate,
                                 const FootskateParams& params,
                                 double floor_m) {
  return {
      .joint_angle = joint_angle_error(model.skeleton, model.chains, truth, estimate),
      .position_error_mm = mean_joint_position_error_mm(
          model.skeleton, model.chains, truth, estimate, model.meters_per_unit),
      .footskate = footskate(model.skeleton, model.chains, estimate, model.meters_per_unit, params),
      .gait = gait_metrics(
          model.skeleton, model.chains, estimate, model.meters_per_unit, {.floor_m = floor_m}),
  };
}

}  // namespace

CaptureEvaluation evaluate_capture(const LocomotionModel& model,
                                   const Capture& capture,
                                   const FootskateParams& params) {
  const Replay replay = replay_capture(model, capture);
  const GaitSignals& g = replay.signals;
  const Motion& truth = replay.truth;
  CaptureEvaluation r;
  r.capture = capture.name;
  r.frames = truth.frames();
  r.speed_m_s = mean_horizontal_speed(g.path.smooth, model.frame_time_s);
  const Walk nearest = nearest_trial_walk(model,
                                          g.pelvis_position,
                                          g.path.heading_rad,
                                          g.path.zigzag_local,
                                          r.speed_m_s,
                                          &r.nearest_trial);
  const Walk mean = mean_pose_walk(model, g.pelvis_position, g.path.heading_rad);
  const auto score = [&](const Walk& w) {
    return evaluate_motion(model, truth, walk_motion(model, w), params, model.floor_m);
  };
  r.model = score(replay.walk);
  r.model_foot_locked = score(foot_lock(model, replay.walk));
  r.baseline_mean_pose = score(mean);
  r.baseline_nearest_trial = score(nearest);
  r.captured_footskate =
      footskate(model.skeleton, model.chains, truth, model.meters_per_unit, params);
  r.captured_gait = gait_metrics(model.skeleton, model.chains, truth, model.meters_per_unit);
  return r;
}

}  // namespace locoid::metrics
