/// @file
/// Where a walk's feet are in contact with the floor (the first half of the cleanup, foot_lock.hpp;
/// Kovar, Schreiner and Gleicher 2002): each toe joint's track with the contact rules' verdicts
/// per frame, and the contact runs the lock holds (training_feet.hpp applies the same rules to
/// the training captures).
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "reference/locomotion/tuning.hpp"

namespace locoid {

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

/// Walking has no flight phase: where neither foot is in contact, the slower one within contact
/// height supports while the other swings (FootLockTuning::support_swing_speed_fraction) or it
/// is slower than the body (support_speed_fraction).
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
