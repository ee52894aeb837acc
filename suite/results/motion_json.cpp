#include "suite/results/motion_json.hpp"

#include <algorithm>
#include <cmath>

#include "suite/results/score_json.hpp"

namespace locoid::suite {

using nlohmann::json;

json numbers_json(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(number_or_null(v));
  return out;
}

json foot_series_json(const metrics::FootSeries& series) {
  json stance = json::array();
  for (bool b : series.stance) stance.push_back(b);
  return {{"toe_height_m", numbers_json(series.toe_height_m)},
          {"speed_m_s", numbers_json(series.speed_m_s)},
          {"stance", stance}};
}

json skeleton_json(const Skeleton& skeleton) {
  json names = json::array(), parents = json::array();
  for (const Joint& j : skeleton.joints()) {
    names.push_back(j.name);
    parents.push_back(j.parent);
  }
  return {{"joint_names", names}, {"parents", parents}};
}

json filmstrip_json(const Skeleton& skeleton,
                    const Motion& motion,
                    double meters_per_unit,
                    double floor_m) {
  json frames = json::array();
  const double duration = motion.frame_time_s * (motion.frames() - 1);
  for (double t = 0; t <= duration + 1e-9; t += kFilmstripIntervalS) {
    const int f =
        std::min(motion.frames() - 1, static_cast<int>(std::lround(t / motion.frame_time_s)));
    const Pose pose = forward_kinematics(skeleton, motion, f);
    json points = json::array();
    for (const Eigen::Vector3d& p : pose.world_p)
      points.push_back(
          {meters_per_unit * p.x(), meters_per_unit * p.y() - floor_m, meters_per_unit * p.z()});
    frames.push_back(points);
  }
  return {{"interval_s", kFilmstripIntervalS}, {"frames", frames}};
}

}  // namespace locoid::suite
