/// @file
/// Where a walk's feet are in contact with the floor (the first half of the cleanup, foot_lock.hpp;
/// Kovar, Schreiner and Gleicher 2002): the floor the model's toes stand on, each toe joint's
/// track with the contact rules' verdicts per frame, and the contact runs the lock holds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/tuning.hpp"

namespace locoid {

/// The floor the model's toe joints stand on (Y, metres): the training trials composed at the
/// model's pelvis height (compose_motion), the median over trials of the floor_percentile of
/// their toe-joint heights: the height of their lowest stance toes (a walking foot is in stance
/// about 60 % of the time, at one height within a centimetre). learn stores it (floor_m).
double training_floor_m(const LocomotionModel& model);

/// One toe joint's track over the walk (metres) and the contact rules' verdicts per frame.
struct FootTrack {
  std::vector<Eigen::Vector3d> toe;
  std::vector<double> speed;   ///< horizontal, central differences (m/s)
  std::vector<bool> contact;   ///< within contact height and slow (FootLockTuning)
  std::vector<bool> on_floor;  ///< within floor contact height, slower than the floor speed
};

/// The verdicts for a toe track (metres) sampled every dt seconds.
FootTrack foot_track(std::vector<Eigen::Vector3d> toe,
                     double dt,
                     double floor_m,
                     double walking_speed,
                     const FootLockTuning& tuning);

/// Walking has no flight phase (FootLockTuning::support_swing_speed_fraction): where neither
/// foot is in contact while one swings, the slower one within contact height supports.
void add_support_contacts(std::array<FootTrack, 2>& feet,
                          double floor_m,
                          double walking_speed,
                          const FootLockTuning& tuning);

/// One contact: its core [core_begin, core_end) by the contact rules (the lock point is the toe's
/// mean over it) and [begin, end), the core lasting on while the toe stays on the floor.
struct ContactRun {
  Eigen::Index core_begin, core_end, begin, end;
};

/// The contacts of a foot: runs of `contact` of at least min_contact_s after gaps shorter than
/// max_gap_s were filled, each extended while on_floor, for at most max_floor_extension_s and up
/// to the next run.
std::vector<ContactRun> contact_runs(const FootTrack& foot,
                                     double dt,
                                     const FootLockTuning& tuning);

}  // namespace locoid
