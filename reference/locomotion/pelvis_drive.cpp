#include "reference/locomotion/pelvis_drive.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/skeleton/chains.hpp"

namespace locoid {

PelvisDrive pelvis_drive(const LocomotionModel& model, const Capture& capture) {
  const std::string who = "walk --pelvis-from " + capture.name;
  const ChainAssignment chains = assign_chains(capture.skeleton, &capture.motion);
  const double meters_per_unit =
      estimate_units(capture.skeleton, capture.motion, chains).meters_per_unit;
  const Capture at_rate = at_frame_time(capture, model.frame_time_s);
  if (at_rate.motion.frames() < 2)
    throw std::invalid_argument(who + ": expected a walk of many frames, got " +
                                std::to_string(at_rate.motion.frames()) +
                                " (hint: the capture is shorter than one model frame)");
  PelvisDrive drive;
  Eigen::Matrix3Xd& X = drive.trajectory.position;
  X = pose_pelvis(at_rate, chains.pelvis).pelvis_position * meters_per_unit;
  const double height = X.row(1).mean();
  if (!(height > 0 && std::isfinite(height)))
    throw std::invalid_argument(who + ": expected the pelvis above the floor (mean height > 0 m)" +
                                ", got " + std::to_string(height) +
                                " m (hint: BVH captures are Y up with the floor at Y = 0)");
  drive.scale = model.pelvis_height_m / height;
  const Eigen::Vector3d ground(X(0, 0), 0, X(2, 0));
  X = ((X.colwise() - ground) * drive.scale).colwise() + ground;
  drive.trajectory.heading_rad =
      split_pelvis_path(X, model.cutoff_hz, model.frame_time_s, who).heading_rad;
  return drive;
}

}  // namespace locoid
