/// @file
/// An artificial path as the smooth pelvis path X_bar of a walk: the path walked at a constant
/// speed, one point per frame, at the learned pelvis height (then the zig-zags: zigzag.hpp).
#pragma once

#include <Eigen/Core>

#include "reference/locomotion/path.hpp"
#include "reference/locomotion/trajectory.hpp"

namespace locoid {

/// X_bar (world metres: ground (a, b) -> (a, height, -b)) and theta = psi + pi / 2
/// (facing_rotation), unwrapped, at frames t = 0 .. K at arc length s = t v dt, K = floor(length
/// / (v dt)) (at least 1; a path shorter than one step is walked in one): frame t does not depend
/// on the path beyond it, and the walk stops within one step (v dt) of the path's end. Throws
/// std::invalid_argument for a speed or frame time that is not positive and finite, or a path of
/// zero length.
PelvisTrajectory sample_path_walk(const Path& path,
                                  double speed_m_s,
                                  double frame_time_s,
                                  double height_m);

}  // namespace locoid
