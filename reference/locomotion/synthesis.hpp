/// @file
/// Synthesis with a learned locomotion model (Suleiman et al., section IV, Figs. 3 and 4): the
/// cascade preprocessing -> PS -> S1, S2, S3 -> (lower neck) -> S4, S5, run frame by frame as
/// a few small matrix-vector products, and the result as a motion on the learned skeleton.
#pragma once

#include <Eigen/Core>
#include <array>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// One sub-model's response y = G(u - u_mean) + y_mean from x0 (u: m x N; the output-only
/// model takes a 0 x N u).
Eigen::MatrixXd simulate_sub_model(const SubModel& sub_model,
                                   const Eigen::Ref<const Eigen::MatrixXd>& u,
                                   const Eigen::VectorXd& x0);

/// One initial state per sub-model (indexed by SubModelId).
struct InitialStates {
  std::array<Eigen::VectorXd, kSubModelCount> x0;
};

/// The default when no start pose is given: every state zero, i.e. each sub-model starts at its
/// operating point (the training mean pose); used with a warm-up of one stride along a path
/// (stride_frames, walk_along_smooth_path) and of pelvis_warmup_frames behind a captured pelvis
/// (walk_from_pelvis). A training trial's identified x0 is not a better start: it was fitted with
/// that trial's inputs, and with another input it starts a transient (Bandai, learned on 7 normal
/// walks, 008 held out: 14.4 degrees mean error instead of 7.4).
InitialStates zero_initial_states(const LocomotionModel& model);

/// How long the cascade is warmed up before a captured pelvis drives it (replay_capture, `walk
/// --pelvis-from`): two strides. The bounded state memory (0.15 s) does not make one stride
/// enough: the zero state's transient through PS, S3 and the arms outlasts it. Measured on the
/// Bandai walks, leave-one-out, one stride against two: held-out walk 002's first 0.5 s at 17.9
/// against 5.9 degrees mean joint-angle error (2.5 once walking), and `walk --pelvis-from` of it
/// refused (the right arm 0.81 rad at frame 0, the training's 1.17-1.31 +- 0.35); `eval` over the
/// 10 captures 4.12 against 4.08 degrees on average, three strides as two (with the reflected
/// past; with the capture's own, captured_past, one stride 3.83 against 3.61).
Eigen::Index pelvis_warmup_frames(const LocomotionModel& model);

/// The identified initial states (all
/// seven, so their gait phases agree) of the training trial whose speed is nearest `speed_m_s`.
/// Also returns that trial's index through `trial` when not null.
InitialStates nearest_trial_initial_states(const LocomotionModel& model,
                                           double speed_m_s,
                                           std::size_t* trial = nullptr);

/// The paper's eq. (16) for every sub-model, from the first s frames (s: that sub-model's block
/// rows) of a reference clip on the learned skeleton (its signals by extract_gait_signals).
/// Throws std::invalid_argument if the clip is shorter than the largest s.
InitialStates start_pose_initial_states(const LocomotionModel& model, const GaitSignals& clip);

/// A synthesized walk: everything compose_motion needs.
struct Walk {
  Eigen::Matrix3Xd pelvis_position;  ///< X, world metres
  Eigen::VectorXd heading_rad;
  Eigen::Matrix3Xd pelvis_rotation;       ///< PS output: exp-map without heading
  std::array<Eigen::MatrixXd, 5> chains;  ///< S1..S5 outputs
};

/// The paper's second mode: a given pelvis trajectory X (3 x N, world metres) and its heading
/// drive PS and S1..S5; no preprocessing.
/// With warmup_frames > 0 (at most N - 1) the cascade first runs through that many frames of
/// past in front of the trajectory (captured_past, warmup_past.hpp: a repeated stride of the
/// walk, standing still for a capture that starts at rest), starting from x0 there, and those
/// frames are dropped: the walk then starts in the state its own input leads to instead of a
/// transient (zero states: up to 180 degrees of knee error in the first 20 frames of a Bandai
/// walk).
Walk walk_from_pelvis(const LocomotionModel& model,
                      const Eigen::Matrix3Xd& pelvis_position,
                      const Eigen::VectorXd& heading_rad,
                      const InitialStates& x0,
                      Eigen::Index warmup_frames = 0);

/// A capture replayed through the model: its own pelvis trajectory (model_signals) drives
/// walk_from_pelvis from zero initial states warmed up for pelvis_warmup_frames. What `locoid
/// eval`, the suite's locomotion cases and the tests compare with the capture (`truth`, resampled).
struct Replay {
  GaitSignals signals;
  Motion truth;
  Walk walk;
};
Replay replay_capture(const LocomotionModel& model, const Capture& capture);

/// How walk_along_smooth_path plays the zig-zag oscillator (the output-only model of eq. 20).
enum class ZigzagOscillator {
  /// sustained_oscillator (gait_oscillator.hpp) at r = step_frequency_at(v) / step frequency, v
  /// the path's mean speed: the gait keeps its amplitude for any duration and its cadence
  /// follows speed (Bandai, 60 s line: knee range 40 -> 1 deg with the free response). Its
  /// state is fitted to the zig-zag of the training trial nearest in speed (x0's preprocessing
  /// entry is not used).
  kSustained,
  /// The paper's free response C A^t z0 + y_mean: it decays (rho(A) = 0.998 on Bandai, 1/e in
  /// 17 s) at the training cadence whatever the speed.
  kFreeResponse,
};

/// An artificial smooth path X_bar (3 x N, world metres, e.g. from sample_path_walk) and its
/// heading: the output-only model adds the zig-zags back, X = X_bar + R_y(theta) X_tilde, then
/// walk_from_pelvis. warmup_frames as there, but the past is the time-reflected smooth path
/// (reflected_past; zig-zags included): an artificial path has no stride to repeat.
Walk walk_along_smooth_path(const LocomotionModel& model,
                            const Eigen::Matrix3Xd& smooth_path,
                            const Eigen::VectorXd& heading_rad,
                            const InitialStates& x0,
                            Eigen::Index warmup_frames = 0,
                            ZigzagOscillator oscillator = ZigzagOscillator::kSustained);

/// How far the pelvis may stray horizontally from the smooth path it walks (m): the zig-zag is a
/// few centimetres; a diverging zig-zag oscillator goes metres away.
inline constexpr double kPelvisPathToleranceM = 0.5;
/// How far an exp-map component may leave the training range [min, max] of its channel (rad):
/// max(half the range, 20 degrees). A walk off by more is not a walk the model learned.
inline constexpr double kTrainingRangeMarginRad = 0.35;

/// Per exp-map component, the least and the largest value over the training trials, and how far
/// beyond them a walk may go: max(half the range, kTrainingRangeMarginRad) (empty vectors for a
/// model without trials).
struct TrainingRange {
  Eigen::VectorXd lo, hi, margin;
};
TrainingRange pelvis_training_range(const LocomotionModel& model);
TrainingRange chain_training_range(const LocomotionModel& model, Chain chain);

/// What drove a walk, for check_walk's message: along a path a walk off the training range is a
/// model that diverges; driven by a capture's pelvis it is, first, a capture unlike the
/// training's (a crouch, a run).
enum class WalkDriver { kPath, kCapturedPelvis };

/// Throws std::runtime_error with one line ("walk: the synthesized walk diverges: ..." or "walk:
/// the capture's pelvis drives the model outside what it learned: ...": what, where, the value,
/// the bound, a hint) unless every value of the walk is finite, the pelvis stays within
/// kPelvisPathToleranceM of `smooth_path` (horizontally; skipped when null) and every exp-map
/// component of the pelvis rotation and the chains stays within the training trials' range of
/// its channel widened by max(half the range, kTrainingRangeMarginRad).
void check_walk(const LocomotionModel& model,
                const Walk& walk,
                const Eigen::Matrix3Xd* smooth_path,
                WalkDriver driver = WalkDriver::kPath);

/// The walk as a motion on the model's skeleton (compose_motion with the template frame).
Motion walk_motion(const LocomotionModel& model, const Walk& walk);

}  // namespace locoid
