#include "reference/skeleton/skeleton.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace locoid {

bool is_rotation(Channel c) { return static_cast<int>(c) >= 3; }
int channel_axis(Channel c) { return static_cast<int>(c) % 3; }

void Skeleton::validate_channels(const std::string& name,
                                 const std::vector<Channel>& channels) const {
  std::array<bool, 6> seen{};
  for (Channel c : channels) {
    if (seen[static_cast<std::size_t>(c)])
      throw std::invalid_argument("skeleton: joint '" + name + "': channel " +
                                  std::string(to_string(c)) +
                                  " appears twice (expected each channel at most once)");
    seen[static_cast<std::size_t>(c)] = true;
  }
}

int Skeleton::add_joint(Joint joint) {
  if (joint.name.empty())
    throw std::invalid_argument("skeleton: expected a joint name, got an empty one");
  if (find(joint.name))
    throw std::invalid_argument("skeleton: duplicate joint name '" + joint.name +
                                "' (hint: joint names must be unique)");
  const int n = size();
  if (n == 0 && joint.parent != -1)
    throw std::invalid_argument("skeleton: the first joint '" + joint.name +
                                "' must be the root (parent -1), got parent " +
                                std::to_string(joint.parent));
  if (n > 0 && (joint.parent < 0 || joint.parent >= n))
    throw std::invalid_argument("skeleton: joint '" + joint.name + "': expected a parent in [0, " +
                                std::to_string(n) + "), got " + std::to_string(joint.parent) +
                                " (hint: add parents before children; one root only)");
  if (!joint.offset.allFinite() || (joint.end_site && !joint.end_site->allFinite()))
    throw std::invalid_argument("skeleton: joint '" + joint.name + "': offset is not finite");
  validate_channels(joint.name, joint.channels);
  joints_.push_back(std::move(joint));
  children_.emplace_back();
  if (joints_.back().parent >= 0)
    children_[static_cast<std::size_t>(joints_.back().parent)].push_back(n);
  relayout();
  return n;
}

void Skeleton::set_channels(int index, std::vector<Channel> channels) {
  Joint& j = joints_.at(static_cast<std::size_t>(index));
  validate_channels(j.name, channels);
  j.channels = std::move(channels);
  relayout();
}

void Skeleton::set_end_site(int index, std::optional<Eigen::Vector3d> offset) {
  Joint& j = joints_.at(static_cast<std::size_t>(index));
  if (offset && !offset->allFinite())
    throw std::invalid_argument("skeleton: joint '" + j.name + "': End Site offset is not finite");
  j.end_site = offset;
}

void Skeleton::relayout() {
  first_channel_.resize(joints_.size());
  int c = 0;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    first_channel_[i] = c;
    c += static_cast<int>(joints_[i].channels.size());
  }
  channel_count_ = c;
}

std::optional<int> Skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

void Skeleton::scale(double factor) {
  for (Joint& j : joints_) {
    j.offset *= factor;
    if (j.end_site) *j.end_site *= factor;
  }
}

std::optional<EulerOrder> rotation_order(const Joint& joint) {
  std::array<int, 3> axes{};
  int n = 0;
  for (Channel c : joint.channels) {
    if (!is_rotation(c)) continue;
    if (n == 3) return std::nullopt;
    axes[static_cast<std::size_t>(n++)] = channel_axis(c);
  }
  if (n != 3) return std::nullopt;
  return euler_order_from_axes(axes);
}

Eigen::Matrix3d local_rotation(const Joint& joint, const double* values) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (std::size_t i = 0; i < joint.channels.size(); ++i)
    if (is_rotation(joint.channels[i]))
      R = R * axis_rotation(channel_axis(joint.channels[i]), values[i] * kDegToRad);
  return R;
}

Eigen::Vector3d local_translation(const Joint& joint, const double* values) {
  Eigen::Vector3d t = joint.offset;
  for (std::size_t i = 0; i < joint.channels.size(); ++i)
    if (!is_rotation(joint.channels[i])) t[channel_axis(joint.channels[i])] = values[i];
  return t;
}

namespace {
void check_frame(const Skeleton& skeleton, Eigen::Index size) {
  if (size != skeleton.channel_count())
    throw std::invalid_argument("forward_kinematics: expected a frame of " +
                                std::to_string(skeleton.channel_count()) + " channel values, got " +
                                std::to_string(size) + " (hint: one value per channel)");
}
}  // namespace

std::vector<Eigen::Quaterniond> local_rotations(const Skeleton& skeleton,
                                                const Eigen::Ref<const Eigen::VectorXd>& frame) {
  check_frame(skeleton, frame.size());
  std::vector<Eigen::Quaterniond> q;
  q.reserve(static_cast<std::size_t>(skeleton.size()));
  for (int j = 0; j < skeleton.size(); ++j)
    q.emplace_back(local_rotation(skeleton.joint(j), frame.data() + skeleton.first_channel(j)));
  return q;
}

Pose forward_kinematics(const Skeleton& skeleton, const Eigen::Ref<const Eigen::VectorXd>& frame) {
  check_frame(skeleton, frame.size());
  const auto n = static_cast<std::size_t>(skeleton.size());
  Pose pose;
  pose.world_p.resize(n);
  pose.world_q.resize(n);
  pose.end_site_p.assign(n, Eigen::Vector3d::Constant(std::nan("")));
  std::vector<Eigen::Matrix3d> world_R(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joint(static_cast<int>(j));
    const double* v = frame.data() + skeleton.first_channel(static_cast<int>(j));
    const Eigen::Matrix3d R = local_rotation(joint, v);
    const Eigen::Vector3d t = local_translation(joint, v);
    if (joint.parent < 0) {
      world_R[j] = R;
      pose.world_p[j] = t;
    } else {
      const auto p = static_cast<std::size_t>(joint.parent);
      world_R[j] = world_R[p] * R;
      pose.world_p[j] = pose.world_p[p] + world_R[p] * t;
    }
    pose.world_q[j] = Eigen::Quaterniond(world_R[j]).normalized();
    if (joint.end_site) pose.end_site_p[j] = pose.world_p[j] + world_R[j] * *joint.end_site;
  }
  return pose;
}

Pose forward_kinematics(const Skeleton& skeleton, const Motion& motion, int f) {
  if (f < 0 || f >= motion.frames())
    throw std::invalid_argument("forward_kinematics: frame " + std::to_string(f) +
                                " out of range [0, " + std::to_string(motion.frames()) + ")");
  const Eigen::VectorXd frame = motion.values.row(f).transpose();
  return forward_kinematics(skeleton, frame);
}

}  // namespace locoid
