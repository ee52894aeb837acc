/// @file
/// The past the cascade is warmed up on before a walk's first frame (synthesize.hpp): zero initial
/// states are the mean pose, and the bounded-memory models (rho <= 0.8) forget them within a
/// stride only if the frames before the first one are a plausible walk into it. Three pasts:
/// a time reflection (along a path), a repeated stride (behind a walking captured pelvis) and
/// standing still (behind a capture that starts at rest).
#pragma once

#include <Eigen/Core>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/trajectory.hpp"
#include "reference/locomotion/tuning.hpp"

namespace locoid {

/// How many frames the cascade is warmed up on before the first frame: WarmupTuning's strides
/// (one along a path, two behind a captured pelvis) of stride_frames. Why two behind a pelvis:
/// the bounded state memory (0.15 s) does not make one stride enough: the zero state's transient
/// through PS, S3 and the arms outlasts it. Measured on the Bandai walks, leave-one-out, one
/// stride against two: held-out walk 002's first 0.5 s at 17.9 against 5.9 degrees mean
/// joint-angle error (2.5 once walking), and `walk --pelvis-from` of it refused (the right arm
/// 0.81 rad at frame 0, the training's 1.17-1.31 +- 0.35); `eval` over the 10 captures 4.12
/// against 4.08 degrees on average, three strides as two.
Eigen::Index warmup_frames(const LocomotionModel& model, WalkDriver driver);

/// Every function below returns a pelvis trajectory with k frames of past in front: 3 x (k + N)
/// positions (world metres) and k + N headings, frame 0 of the trajectory at index k.

/// The time-reflected copy of frames k .. 1 in front: horizontally X(-j) = 2 X(0) - X(j) (odd
/// reflection about frame 0: continuous position and velocity there), the height Y(-j) = Y(j)
/// and theta(-j) = theta(j). The point-reflected path moves, at -j, in the direction it moves at
/// +j, hence theta(j): 2 theta(0) - theta(j) turned the body sideways to its motion on a curving
/// start (an S-curve began with the knee at 92 degrees and the toe 27 cm up; now 72 and 10). The
/// height is not point-reflected: from a bob low that put the pelvis below its lowest (a crouch).
/// Requires k < N.
PelvisTrajectory reflected_past(const Eigen::Matrix3Xd& X,
                                const Eigen::VectorXd& theta,
                                Eigen::Index k);

/// The lag T, in frames, at which a walking pelvis best repeats its start: the T in
/// [shortest_lag_strides, longest_lag_strides] x `stride_frames` minimizing the mean squared
/// difference of PS's inputs (heading-frame velocity and height, pelvis_motion_inputs) between
/// frames j and j + T, j < T. 0 when the trajectory is shorter than two of the shortest lags. Step
/// lengths and cadence differ between walks (Bandai: 1.03-1.25 m/s at 106-112 steps/min), so the
/// stride is measured on the walk, not taken from the model.
Eigen::Index repeating_lag(const Eigen::Matrix3Xd& X,
                           const Eigen::VectorXd& theta,
                           double frame_time_s,
                           Eigen::Index stride_frames,
                           const WarmupTuning& tuning);

/// Frames 0 .. T-1 repeated k frames into the past, each copy moved by the rigid motion g (a
/// yaw by theta(0) - theta(T), then a translation) that takes frame T's position and heading onto
/// frame 0's: X(-j) = g(X(T - j)), theta(-j) = theta(T - j) + theta(0) - theta(T), and so on
/// copy by copy. The past walks into frame 0 as frame T - 1 walked into frame T, in the walk's
/// own cadence and turning, where a reflection walks backwards into it (the arms and legs then
/// start in the phase of a walk that reverses). Requires 0 < T < N.
PelvisTrajectory periodic_past(const Eigen::Matrix3Xd& X,
                               const Eigen::VectorXd& theta,
                               Eigen::Index k,
                               Eigen::Index T);

/// k frames standing at frame 0's position and heading.
PelvisTrajectory standing_past(const Eigen::Matrix3Xd& X,
                               const Eigen::VectorXd& theta,
                               Eigen::Index k);

/// The past of a captured pelvis: standing_past if its horizontal speed over the first
/// start_window_s is below kHeadingMinSpeed (a capture that starts at rest), else
/// periodic_past at repeating_lag, else (too short to find a lag) reflected_past. Measured on
/// the Bandai leave-one-out (learn on 9 walks, `eval` the 10th; mean joint-angle error, degrees),
/// the reflection against this: mean 4.08 / 3.61, held-out turn-left 6.45 / 5.35, turn-right
/// 7.63 / 6.08; the turns' first 10 frames 13-14 / 4-5 (they are 100 frames long, so the
/// reflection's start transient weighed on them most). With the model's stride as the lag
/// instead of the walk's own: mean 3.615 against 3.610 (the Bandai walks' cadence is within 6 %
/// of their mean; the search is for captures at other speeds, whose cadence differs by up to 30
/// %). Walk 001, the one that starts at rest: 3.76 reflected, 3.79 periodic, 3.74 standing.
/// Requires k < N.
PelvisTrajectory captured_past(const Eigen::Matrix3Xd& X,
                               const Eigen::VectorXd& theta,
                               Eigen::Index k,
                               double frame_time_s,
                               Eigen::Index stride_frames,
                               const WarmupTuning& tuning);

}  // namespace locoid
