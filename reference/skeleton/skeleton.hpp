/// @file
/// A joint hierarchy (names, parents, offsets, the channel layout of each joint), motion frames
/// in that layout, and forward kinematics to world joint positions and rotations.
///
/// Frames: each joint's local frame is placed in its parent's by p_parent = t + parent_R_child *
/// p_child, with parent_R_child the product of the joint's rotation channels in channel order
/// (BVH: "Zrotation Xrotation Yrotation" gives Rz Rx Ry) and t the offset. A joint's position
/// channels, when present, replace the matching offset components (the Bandai files need this:
/// their Hips offset and Hips position both hold the hip height). Channel values are kept as the
/// file has them: positions in file units, angles in degrees.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reference/enum_names.hpp"
#include "reference/rotation/euler.hpp"

namespace locoid {

/// BVH rotation channels are in degrees.
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// One BVH channel.
enum class Channel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };
/// The one spelling of each channel: BVH files, the model file's channels attribute, messages.
constexpr std::array<EnumName<Channel>, 6> enum_names(Channel) {
  return {{{Channel::kXposition, "Xposition"},
           {Channel::kYposition, "Yposition"},
           {Channel::kZposition, "Zposition"},
           {Channel::kXrotation, "Xrotation"},
           {Channel::kYrotation, "Yrotation"},
           {Channel::kZrotation, "Zrotation"}}};
}

/// "Xposition" ... "Zrotation".
inline std::string_view to_string(Channel c) { return enum_name(c); }
/// Parses a BVH channel name (exact spelling, case-insensitive); nullopt if unknown.
inline std::optional<Channel> parse_channel(std::string_view name) {
  return find_enum<Channel>(name, /*ignore_case=*/true);
}
bool is_rotation(Channel c);
/// 0, 1, 2 for X, Y, Z.
int channel_axis(Channel c);

struct Joint {
  std::string name;
  int parent = -1;                                   ///< index of the parent, -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< in the parent's frame, file units
  std::vector<Channel> channels;                     ///< in file order, at most one of each
  std::optional<Eigen::Vector3d> end_site;           ///< BVH "End Site" offset, if any
};

/// The hierarchy. Joints are stored parents first (parent index < joint index), so one forward
/// pass computes forward kinematics.
class Skeleton {
 public:
  /// Appends a joint and returns its index. Throws std::invalid_argument (expected/got/hint) if
  /// the name is empty or already used, the parent is not an earlier joint (or -1 for the first
  /// joint only), a channel repeats, or an offset is not finite.
  int add_joint(Joint joint);

  int size() const { return static_cast<int>(joints_.size()); }
  const Joint& joint(int index) const { return joints_.at(static_cast<std::size_t>(index)); }
  const std::vector<Joint>& joints() const { return joints_; }
  /// Index of the joint called `name` (exact match), if any.
  std::optional<int> find(std::string_view name) const;
  /// Children of a joint, in file order.
  const std::vector<int>& children(int index) const {
    return children_.at(static_cast<std::size_t>(index));
  }
  /// Channels of all joints together (the width of a motion frame).
  int channel_count() const { return channel_count_; }
  /// Column of the joint's first channel in a motion frame.
  int first_channel(int index) const { return first_channel_.at(static_cast<std::size_t>(index)); }
  /// Multiplies every offset and end site by `factor` (unit conversion; positions in motion
  /// frames are scaled by scale_positions in motion_ops.hpp).
  void scale(double factor);
  /// Replaces the channel list of joint `index` (e.g. another rotation order). Same checks as
  /// add_joint; column layout is recomputed.
  void set_channels(int index, std::vector<Channel> channels);
  /// Sets (or clears) the End Site offset of joint `index`. Throws std::invalid_argument if not
  /// finite.
  void set_end_site(int index, std::optional<Eigen::Vector3d> offset);

 private:
  void validate_channels(const std::string& name, const std::vector<Channel>& channels) const;
  void relayout();
  std::vector<Joint> joints_;
  std::vector<std::vector<int>> children_;
  std::vector<int> first_channel_;
  int channel_count_ = 0;
};

/// Motion in the skeleton's channel layout: values is frames x channel_count(), positions in
/// file units, angles in degrees, as BVH stores them.
struct Motion {
  double frame_time_s = 1.0 / 30.0;
  Eigen::MatrixXd values;

  int frames() const { return static_cast<int>(values.rows()); }
};

/// The rotation order of a joint whose rotation channels are three distinct axes, if so.
std::optional<EulerOrder> rotation_order(const Joint& joint);

/// parent_R_child of one joint from its own channel values (`values` holds the joint's
/// channels in its channel order, degrees for rotations).
Eigen::Matrix3d local_rotation(const Joint& joint, const double* values);
/// The joint's translation in its parent's frame: the offset, with position channels replacing
/// the matching components.
Eigen::Vector3d local_translation(const Joint& joint, const double* values);

/// World positions and rotations of every joint for one frame.
struct Pose {
  std::vector<Eigen::Vector3d> world_p;     ///< joint origins, file units
  std::vector<Eigen::Quaterniond> world_q;  ///< world_R_joint
  std::vector<Eigen::Vector3d> end_site_p;  ///< valid where joint(i).end_site is set, else NaN
};

/// Forward kinematics of one frame (`frame` has channel_count() values). Throws
/// std::invalid_argument if the frame has the wrong size.
Pose forward_kinematics(const Skeleton& skeleton, const Eigen::Ref<const Eigen::VectorXd>& frame);

/// Forward kinematics of frame `f` of a motion.
Pose forward_kinematics(const Skeleton& skeleton, const Motion& motion, int f);

/// Local rotations parent_R_child of every joint for one frame.
std::vector<Eigen::Quaterniond> local_rotations(const Skeleton& skeleton,
                                                const Eigen::Ref<const Eigen::VectorXd>& frame);

}  // namespace locoid
