#include "metrics/motion_scores.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "reference/locomotion/path.hpp"
#include "reference/rotation/rotation.hpp"

namespace locoid::metrics {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void validate_pair(const Skeleton& skeleton,
                   const Motion& truth,
                   const Motion& estimate,
                   const std::string& who) {
  validate_motion(skeleton, truth, who + ": truth");
  validate_motion(skeleton, estimate, who + ": estimate");
  if (truth.frames() != estimate.frames())
    throw std::invalid_argument(who + ": expected the estimate to have the truth's " +
                                std::to_string(truth.frames()) + " frames, got " +
                                std::to_string(estimate.frames()) +
                                " (hint: resample both to one frame time and trim to one length)");
}

}  // namespace

void validate_motion(const Skeleton& skeleton,
                     const Motion& motion,
                     const std::string& who,
                     int min_frames) {
  if (motion.values.cols() != skeleton.channel_count())
    throw std::invalid_argument(who + ": expected " + std::to_string(skeleton.channel_count()) +
                                " channels per frame (the skeleton's), got " +
                                std::to_string(motion.values.cols()) +
                                " (hint: score motions on the skeleton they were made for)");
  if (motion.frames() < min_frames)
    throw std::invalid_argument(who + ": expected at least " + std::to_string(min_frames) +
                                " frames, got " + std::to_string(motion.frames()) +
                                " (hint: the motion is too short to score)");
  if (!(std::isfinite(motion.frame_time_s) && motion.frame_time_s > 0))
    throw std::invalid_argument(who + ": expected a positive frame time, got " +
                                std::to_string(motion.frame_time_s) + " s (hint: 1 / fps)");
  if (!motion.values.allFinite())
    throw std::invalid_argument(who + ": expected finite channel values, got NaN or Inf " +
                                "(hint: the motion was not computed correctly)");
}

AngleStats angle_stats(std::vector<double> angles_deg) {
  AngleStats s;
  if (angles_deg.empty()) return s;
  std::sort(angles_deg.begin(), angles_deg.end());
  double sum = 0, sum_sq = 0;
  for (const double a : angles_deg) {
    sum += a;
    sum_sq += a * a;
  }
  const double n = static_cast<double>(angles_deg.size());
  s.mean_deg = sum / n;
  s.rms_deg = std::sqrt(sum_sq / n);
  s.max_deg = angles_deg.back();
  // Linear interpolation between the order statistics at rank 0.95 (n - 1).
  const double rank = 0.95 * (n - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, angles_deg.size() - 1);
  s.p95_deg = angles_deg[lo] + (rank - static_cast<double>(lo)) * (angles_deg[hi] - angles_deg[lo]);
  return s;
}

JointAngleError joint_angle_error(const Skeleton& skeleton,
                                  const ChainAssignment& chains,
                                  const Motion& truth,
                                  const Motion& estimate) {
  validate_pair(skeleton, truth, estimate, "joint_angle_error");
  const int frames = truth.frames();
  std::vector<double> pelvis;
  std::array<std::vector<std::vector<double>>, 5> chain_angles;
  for (std::size_t c = 0; c < 5; ++c) chain_angles[c].resize(chains.chains[c].size());
  for (int f = 0; f < frames; ++f) {
    const Pose pose_t = forward_kinematics(skeleton, truth, f);
    const Pose pose_e = forward_kinematics(skeleton, estimate, f);
    const auto pelvis_t = static_cast<std::size_t>(chains.pelvis);
    pelvis.push_back(kDegPerRad * geodesic_angle(remove_heading(pose_t.world_q[pelvis_t]),
                                                 remove_heading(pose_e.world_q[pelvis_t])));
    const auto local_t = local_rotations(skeleton, truth.values.row(f).transpose());
    const auto local_e = local_rotations(skeleton, estimate.values.row(f).transpose());
    for (std::size_t c = 0; c < 5; ++c)
      for (std::size_t i = 0; i < chains.chains[c].size(); ++i) {
        const auto j = static_cast<std::size_t>(chains.chains[c][i]);
        chain_angles[c][i].push_back(kDegPerRad * geodesic_angle(local_t[j], local_e[j]));
      }
  }
  JointAngleError result;
  std::vector<double> all = pelvis;
  result.per_joint.emplace_back(skeleton.joint(chains.pelvis).name, angle_stats(pelvis));
  for (std::size_t c = 0; c < 5; ++c) {
    std::vector<double> pooled;
    for (std::size_t i = 0; i < chains.chains[c].size(); ++i) {
      result.per_joint.emplace_back(skeleton.joint(chains.chains[c][i]).name,
                                    angle_stats(chain_angles[c][i]));
      pooled.insert(pooled.end(), chain_angles[c][i].begin(), chain_angles[c][i].end());
    }
    all.insert(all.end(), pooled.begin(), pooled.end());
    result.per_chain.emplace_back(std::string(to_string(kAllChains[c])), angle_stats(pooled));
  }
  result.all = angle_stats(std::move(all));
  return result;
}

double mean_joint_position_error_mm(const Skeleton& skeleton,
                                    const ChainAssignment& chains,
                                    const Motion& truth,
                                    const Motion& estimate,
                                    double meters_per_unit) {
  validate_pair(skeleton, truth, estimate, "mean_joint_position_error_mm");
  if (!(std::isfinite(meters_per_unit) && meters_per_unit > 0))
    throw std::invalid_argument(
        "mean_joint_position_error_mm: expected a positive meters_per_unit, "
        "got " +
        std::to_string(meters_per_unit) + " (hint: estimate_units gives it for a BVH file)");
  const auto pelvis = static_cast<std::size_t>(chains.pelvis);
  // Joint positions in the pelvis's heading frame: twist^-1 (p_joint - p_pelvis).
  auto root_relative = [&](const Pose& pose, std::size_t j) -> Eigen::Vector3d {
    return heading_twist(pose.world_q[pelvis]).conjugate() *
           (pose.world_p[j] - pose.world_p[pelvis]);
  };
  double sum = 0;
  long count = 0;
  for (int f = 0; f < truth.frames(); ++f) {
    const Pose pose_t = forward_kinematics(skeleton, truth, f);
    const Pose pose_e = forward_kinematics(skeleton, estimate, f);
    for (const auto& chain : chains.chains)
      for (const int joint : chain) {
        const auto j = static_cast<std::size_t>(joint);
        sum += (root_relative(pose_t, j) - root_relative(pose_e, j)).norm();
        ++count;
      }
  }
  return count == 0 ? 0.0 : 1000.0 * meters_per_unit * sum / static_cast<double>(count);
}

}  // namespace locoid::metrics
