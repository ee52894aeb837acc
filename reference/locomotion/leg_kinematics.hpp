/// @file
/// The world poses of the legs, frame by frame, straight from a walk's signals: what
/// forward_kinematics of walk_motion(model, walk) gives for the pelvis and every joint from it to
/// the feet, without the round trip through Euler angles and whole-skeleton poses. The foot lock
/// runs it once per frame (foot_lock.hpp).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

class LegKinematics {
 public:
  /// Throws std::invalid_argument when a leg joint does not hang below the pelvis.
  LegKinematics(const LocomotionModel& model, const Walk& walk);

  /// Poses frame t (0 <= t < frames of the walk): the pelvis at its position and world
  /// rotation, the chain joints by their exp-maps, the joints between them at the template
  /// frame's rotation, every translation the template frame's.
  void pose(Eigen::Index t);
  /// Of the last posed frame, file units; only for the pelvis and the joints on the way to the
  /// legs' joints.
  const Eigen::Vector3d& position(int joint) const {
    return position_[static_cast<std::size_t>(joint)];
  }
  const Eigen::Quaterniond& rotation(int joint) const {
    return rotation_[static_cast<std::size_t>(joint)];
  }

 private:
  struct Link {
    int joint, parent;
    const Eigen::MatrixXd* signal;  // the chain's exp-maps, or null: a fixed rotation
    Eigen::Index row;
    Eigen::Quaterniond fixed;
    Eigen::Vector3d translation;
  };
  const Walk& walk_;
  int pelvis_;
  double meters_per_unit_;
  std::vector<Link> links_;  // below the pelvis, parents first
  std::vector<Eigen::Vector3d> position_;
  std::vector<Eigen::Quaterniond> rotation_;
};

}  // namespace locoid
