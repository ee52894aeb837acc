#include "reference/locomotion/pelvis_drive.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/motion_ops.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

PelvisDrive pelvis_drive(const LocomotionModel& model, const Capture& capture) {
  const std::string who = "walk --pelvis-from " + capture.name;
  const ChainAssignment chains = assign_chains(capture.skeleton, &capture.motion);
  const double meters_per_unit =
      estimate_units(capture.skeleton, capture.motion, chains).meters_per_unit;
  Motion motion = capture.motion;
  if (std::abs(motion.frame_time_s - model.frame_time_s) > kFrameTimeToleranceS)
    motion = resample(capture.skeleton, motion, model.frame_time_s);
  if (motion.frames() < 2)
    throw std::invalid_argument(who + ": expected a walk of many frames, got " +
                                std::to_string(motion.frames()) +
                                " (hint: the capture is shorter than one model frame)");
  PelvisDrive drive;
  drive.position.resize(3, motion.frames());
  for (int t = 0; t < motion.frames(); ++t)
    drive.position.col(t) = forward_kinematics(capture.skeleton, motion, t)
                                .world_p[static_cast<std::size_t>(chains.pelvis)] *
                            meters_per_unit;
  const double height = drive.position.row(1).mean();
  if (!(height > 0 && std::isfinite(height)))
    throw std::invalid_argument(who + ": expected the pelvis above the floor (mean height > 0 m)" +
                                ", got " + std::to_string(height) +
                                " m (hint: BVH captures are Y up with the floor at Y = 0)");
  drive.scale = model.pelvis_height_m / height;
  const Eigen::Vector3d ground(drive.position(0, 0), 0, drive.position(2, 0));
  drive.position = ((drive.position.colwise() - ground) * drive.scale).colwise() + ground;
  drive.heading_rad =
      split_pelvis_path(drive.position, model.cutoff_hz, model.frame_time_s, who).heading_rad;
  return drive;
}

}  // namespace locoid
