#include "reference/locomotion/path_walk.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace locoid {

PelvisTrajectory sample_path_walk(const Path& path,
                                  double speed_m_s,
                                  double frame_time_s,
                                  double height_m) {
  if (!(std::isfinite(speed_m_s) && speed_m_s > 0))
    throw std::invalid_argument("walk: --speed: expected a speed > 0 m/s, got " +
                                std::to_string(speed_m_s));
  if (!(std::isfinite(frame_time_s) && frame_time_s > 0))
    throw std::invalid_argument("walk: expected a frame time > 0 s, got " +
                                std::to_string(frame_time_s));
  const SampledPath sampled(path);
  const double length = sampled.length_m();
  if (!(length > 0))
    throw std::invalid_argument("walk: the path has no length (hint: give at least one segment)");
  // Steps of exactly speed x frame time, the last one at or before the path's end: frame t is at
  // arc length t v dt whatever the path's length (a walk is causal: its first seconds never
  // depend on where the path ends; steps stretched to end on the path's end made the whole walk's
  // speed depend on its length). No short last step: that made the speed drop in the last frame,
  // and PS answered with a kick (Bandai, 10 m line: knee 91 degrees, toe 21 cm up).
  const double step = speed_m_s * frame_time_s;
  const double steps = std::max(1.0, std::floor(length / step + 1e-9));
  std::vector<double> s;
  for (double k = 0; k <= steps; ++k) s.push_back(std::min(k * step, length));
  PelvisTrajectory out;
  out.position.resize(3, static_cast<Eigen::Index>(s.size()));
  out.heading_rad.resize(static_cast<Eigen::Index>(s.size()));
  for (std::size_t t = 0; t < s.size(); ++t) {
    const PathPose pose = sampled.at(s[t]);
    out.position.col(static_cast<Eigen::Index>(t)) = world_from_path(pose.position, height_m);
    out.heading_rad(static_cast<Eigen::Index>(t)) = pose.heading_rad + std::numbers::pi / 2;
  }
  return out;
}

}  // namespace locoid
