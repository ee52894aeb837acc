/// @file
/// The pelvis trajectory every trajectory stage ends in and the cascade starts from: an
/// artificial path walked (path_walk.hpp) with its zig-zags (zigzag.hpp), a captured pelvis
/// (pelvis_drive.hpp), either with a warm-up past in front (warmup_past.hpp).
#pragma once

#include <Eigen/Core>
#include <string>

namespace locoid {

struct PelvisTrajectory {
  Eigen::Matrix3Xd position;    ///< X (or X_bar), world metres, one column per model frame
  Eigen::VectorXd heading_rad;  ///< theta of the smooth path's tangent, unwrapped

  Eigen::Index frames() const { return position.cols(); }
};

/// What drives a walk: an artificial path or a captured pelvis. It sets the warm-up
/// (warmup_past.hpp) and check_walk's message: along a path a walk off the training range is a
/// model that diverges; driven by a capture's pelvis it is, first, a capture unlike the
/// training's (a crouch, a run).
enum class WalkDriver { kPath, kCapturedPelvis };

/// Throws std::invalid_argument ("<who>: expected one heading per pelvis position ...") unless
/// the trajectory has one heading per position.
void check_trajectory(const PelvisTrajectory& trajectory, const std::string& who);

/// Mean horizontal speed (m/s) along a path (3 x N, world metres) sampled every frame_time_s:
/// its XZ length over its duration (0 for fewer than 2 points).
double mean_horizontal_speed(const Eigen::Matrix3Xd& path, double frame_time_s);

}  // namespace locoid
