#include "reference/locomotion/trajectory.hpp"

#include <cmath>
#include <stdexcept>

namespace locoid {

void check_trajectory(const PelvisTrajectory& trajectory, const std::string& who) {
  if (trajectory.heading_rad.size() != trajectory.position.cols())
    throw std::invalid_argument(who + ": expected one heading per pelvis position (" +
                                std::to_string(trajectory.position.cols()) + "), got " +
                                std::to_string(trajectory.heading_rad.size()));
}

double mean_horizontal_speed(const Eigen::Matrix3Xd& smooth, double frame_time_s) {
  if (smooth.cols() < 2) return 0;
  double length = 0;
  for (Eigen::Index t = 1; t < smooth.cols(); ++t)
    length += std::hypot(smooth(0, t) - smooth(0, t - 1), smooth(2, t) - smooth(2, t - 1));
  return length / (frame_time_s * static_cast<double>(smooth.cols() - 1));
}

}  // namespace locoid
