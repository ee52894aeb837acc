/// @file
/// What the training captures' own feet say (the contacts from the captures, not from constants
/// of one set): the floor their toe joints stand on and the height of a swing toe over its swing.
/// learn stores them (floor_m, stance_height_m, swing_height_m); foot_lock keeps a walk's feet to
/// them.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// One training trial as a motion on the model's skeleton, walked on a straight line: the pelvis
/// carried forward along +Z at the trial's speed plus its zig-zag, at the model's pelvis height,
/// with the trial's own pelvis rotation and chains (compose_motion). A stance toe stands still as
/// it did in the capture, and every joint angle is the capture's.
Motion trial_motion(const LocomotionModel& model, const TrainingTrial& trial);

/// One training trial's toe joints (right, left; metres, Y up) with the pelvis carried forward
/// along +Z at the trial's speed plus its zig-zag, at the model's pelvis height: the trial walked
/// on a straight line, so that a stance toe stands still as it did in the capture.
struct TrainingToes {
  std::array<std::vector<Eigen::Vector3d>, 2> toe;
  double speed_m_s = 0;
};

/// Every training trial's toes (trial_motion, then forward kinematics).
std::vector<TrainingToes> training_toes(const LocomotionModel& model);

/// The floor the model's toe joints stand on (Y, metres): the median over trials of the
/// floor_percentile of their toe-joint heights, i.e. the height of their lowest stance toes (a
/// walking foot is in stance about 60 % of the time, at one height within a centimetre).
double training_floor_m(const LocomotionModel& model);

/// Where the training trials' toes are in contact and in swing, above model.floor_m (metres). The
/// contacts are the walk's own rules (contacts.hpp with model.tuning.foot_lock) on each trial at
/// its speed.
struct TrainingFeet {
  /// The median toe height over the contacts' cores: where foot_lock holds a stance toe (the
  /// floor is the lowest stance toes; the typical one stands a little higher).
  double stance_height_m = 0;
  /// At phase (k + 0.5) / kSwingProfileBins of a swing, the median over every swing; swings more
  /// than twice or less than half the median swing's duration (a contact missed or split) are
  /// left out. Zeros where the trials have no two contacts of one foot.
  Eigen::VectorXd swing_height_m;
};
TrainingFeet training_feet(const LocomotionModel& model);

/// The profile's height at swing phase p in [0, 1] (linear between the bins' middles, held
/// beyond the first and the last).
double swing_height_at(const Eigen::VectorXd& profile_m, double phase);

}  // namespace locoid
