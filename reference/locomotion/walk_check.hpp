/// @file
/// The last stage of synthesis: is the walk one the model learned? Every value finite, the
/// pelvis near its path, every exp-map channel within the training range widened by a margin.
#pragma once

#include <Eigen/Core>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/trajectory.hpp"

namespace locoid {

/// Per exp-map component, the least and the largest value over the training trials, and how far
/// beyond them a walk may go: max(half the range, WalkCheckTuning::training_range_margin_rad)
/// (empty vectors for a model without trials).
struct TrainingRange {
  Eigen::VectorXd lo, hi, margin;
};
struct TrainingRanges {
  TrainingRange pelvis;
  PerChain<TrainingRange> chains;
};
/// Computed once per walk (synthesize.hpp): check_walk and foot_lock read them.
TrainingRanges training_ranges(const LocomotionModel& model);

/// Throws std::runtime_error with one line ("walk: the synthesized walk leaves what the model
/// learned: ..." or "walk: the capture's pelvis drives the model outside what it learned: ...":
/// what, where (frame, seconds, the chain's joint and axis), the value, the bound, a hint) unless
/// every value of the walk is finite, the pelvis stays within pelvis_path_tolerance_m of
/// `smooth_path` (horizontally; skipped when null) and every exp-map component of the pelvis
/// rotation and the chains stays within `ranges`.
void check_walk(const LocomotionModel& model,
                const TrainingRanges& ranges,
                const Walk& walk,
                const Eigen::Matrix3Xd* smooth_path,
                WalkDriver driver = WalkDriver::kPath);

}  // namespace locoid
