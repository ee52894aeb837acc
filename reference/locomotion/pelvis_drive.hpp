/// @file
/// The paper's second mode on any skeleton: the pelvis trajectory of a capture (another
/// person, another skeleton, another unit and frame rate) as the input of a learned model.
#pragma once

#include <Eigen/Core>

#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/trajectory.hpp"

namespace locoid {

/// What PS is driven by: the pelvis position (world metres, Y up) and the heading of its smooth
/// path, one column per model frame.
struct PelvisDrive {
  PelvisTrajectory trajectory;
  double scale = 1;  ///< the capture's metres were multiplied by this (see pelvis_drive)
};

/// The pelvis trajectory of `capture`, on its own skeleton (any layout assign_chains finds a
/// pelvis in, in any unit estimate_units recognizes): resampled to the model's frame time, in
/// metres, and normalized as the paper does so that its mean pelvis height is the training's
/// (model.pelvis_height_m). The normalization scales the whole trajectory about its first
/// ground point (x0, 0, z0), not only its height: a person of other proportions walking at the
/// same Froude number covers distances in the ratio of leg lengths (Alexander 1984, "The gaits
/// of bipedal and quadrupedal animals"), so the steps the model sees stay ones it can take. The
/// heading is split_pelvis_path's at the model's cutoff. Throws std::invalid_argument (the
/// capture's name, expected, got, hint) for a capture without a pelvis, one whose pelvis is not
/// above the floor (Y = 0) or one that does not travel.
PelvisDrive pelvis_drive(const LocomotionModel& model, const Capture& capture);

}  // namespace locoid
