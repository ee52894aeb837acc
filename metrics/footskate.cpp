#include "metrics/footskate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/motion_scores.hpp"

namespace locoid::metrics {
namespace {

struct FootTrack {
  std::vector<bool> contact;  // per step f: below the contact height in frames f and f + 1
  std::vector<double> speed;  // per step f: horizontal speed, m/s
  std::vector<bool> skating;
};

// Centred moving average over steps f - w/2 .. f + (w-1)/2 (scipy's uniform_filter1d, origin 0),
// averaged over the steps that exist rather than padded with zeros, so the first and last steps
// of a clip are not pulled towards 0.
std::vector<double> moving_average(const std::vector<double>& v, int window) {
  const auto n = static_cast<long>(v.size());
  std::vector<double> out(v.size());
  for (long f = 0; f < n; ++f) {
    const long lo = std::max(0L, f - window / 2), hi = std::min(n - 1, f + (window - 1) / 2);
    double sum = 0;
    for (long i = lo; i <= hi; ++i) sum += v[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(f)] = sum / static_cast<double>(hi - lo + 1);
  }
  return out;
}

void require(bool ok, const std::string& what, const std::string& expected, double got) {
  if (!ok)
    throw std::invalid_argument("footskate: " + what + ": expected " + expected + ", got " +
                                std::to_string(got) + " (hint: FootskateParams and units)");
}

}  // namespace

int foot_joint(const ChainAssignment& chains, Chain leg) {
  const std::vector<int>& joints = chains.chain(leg);
  if (joints.empty())
    throw std::invalid_argument("footskate: expected joints in the " + std::string(to_string(leg)) +
                                " chain, got none (hint: use assign_chains on the skeleton)");
  return joints.back();
}

Footskate footskate(const Skeleton& skeleton,
                    const ChainAssignment& chains,
                    const Motion& motion,
                    double meters_per_unit,
                    const FootskateParams& params) {
  validate_motion(skeleton, motion, "footskate", 2);
  require(std::isfinite(meters_per_unit) && meters_per_unit > 0,
          "meters_per_unit",
          "a positive number",
          meters_per_unit);
  require(std::isfinite(params.contact_height_m) && params.contact_height_m > 0,
          "contact_height_m",
          "a positive number of metres",
          params.contact_height_m);
  require(std::isfinite(params.skate_speed_m_s) && params.skate_speed_m_s >= 0,
          "skate_speed_m_s",
          "a non-negative speed in m/s",
          params.skate_speed_m_s);
  require(params.moving_average_frames >= 1,
          "moving_average_frames",
          "at least 1 frame",
          params.moving_average_frames);

  const std::array<int, 2> feet = {foot_joint(chains, Chain::kLeftLeg),
                                   foot_joint(chains, Chain::kRightLeg)};
  const int frames = motion.frames();
  std::array<std::vector<Eigen::Vector3d>, 2> p;  // metres
  for (int f = 0; f < frames; ++f) {
    const Pose pose = forward_kinematics(skeleton, motion, f);
    for (std::size_t k = 0; k < 2; ++k)
      p[k].push_back(meters_per_unit * pose.world_p[static_cast<std::size_t>(feet[k])]);
  }
  double floor_m = std::numeric_limits<double>::infinity();
  for (const auto& track : p)
    for (const Eigen::Vector3d& x : track) floor_m = std::min(floor_m, x.y());

  const auto steps = static_cast<std::size_t>(frames - 1);
  std::array<FootTrack, 2> tracks;
  for (std::size_t k = 0; k < 2; ++k) {
    FootTrack& t = tracks[k];
    for (std::size_t f = 0; f < steps; ++f) {
      t.contact.push_back(p[k][f].y() - floor_m < params.contact_height_m &&
                          p[k][f + 1].y() - floor_m < params.contact_height_m);
      const Eigen::Vector2d d(p[k][f + 1].x() - p[k][f].x(), p[k][f + 1].z() - p[k][f].z());
      t.speed.push_back(d.norm() / motion.frame_time_s);
    }
    const std::vector<double> average = moving_average(t.speed, params.moving_average_frames);
    for (std::size_t f = 0; f < steps; ++f)
      t.skating.push_back(t.contact[f] && t.speed[f] > params.skate_speed_m_s &&
                          average[f] > params.skate_speed_m_s);
  }

  auto score = [&](std::initializer_list<std::size_t> which, double& ratio, double& speed_cm_s) {
    std::size_t skating = 0, contacts = 0;
    double speed_sum = 0;
    for (std::size_t f = 0; f < steps; ++f) {
      bool any = false;
      for (const std::size_t k : which) {
        any = any || tracks[k].skating[f];
        if (tracks[k].contact[f]) {
          ++contacts;
          speed_sum += tracks[k].speed[f];
        }
      }
      skating += any ? 1 : 0;
    }
    ratio = static_cast<double>(skating) / static_cast<double>(steps);
    speed_cm_s = contacts == 0 ? std::numeric_limits<double>::quiet_NaN()
                               : 100.0 * speed_sum / static_cast<double>(contacts);
    return static_cast<int>(contacts);
  };
  Footskate result;
  result.left.contact_frames = score({0}, result.left.skate_ratio, result.left.contact_speed_cm_s);
  result.right.contact_frames =
      score({1}, result.right.skate_ratio, result.right.contact_speed_cm_s);
  score({0, 1}, result.skate_ratio, result.contact_speed_cm_s);
  return result;
}

}  // namespace locoid::metrics
