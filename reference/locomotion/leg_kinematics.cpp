#include "reference/locomotion/leg_kinematics.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/rotation/rotation.hpp"

namespace locoid {

LegKinematics::LegKinematics(const LocomotionModel& model, const Walk& walk)
    : walk_(walk),
      pelvis_(model.chains.pelvis),
      meters_per_unit_(model.meters_per_unit),
      position_(static_cast<std::size_t>(model.skeleton.size())),
      rotation_(static_cast<std::size_t>(model.skeleton.size())) {
  const Skeleton& sk = model.skeleton;
  // Every joint from the pelvis down to the legs' joints, and where its rotation comes from.
  std::vector<int> needed;
  for (Chain leg : {Chain::kRightLeg, Chain::kLeftLeg})
    for (int j : model.chains.chain(leg))
      for (int a = j; a != pelvis_; a = sk.joint(a).parent) {
        if (a < 0)
          throw std::invalid_argument("leg kinematics: joint '" + sk.joint(j).name + "' of the " +
                                      std::string(to_string(leg)) +
                                      " does not hang below the pelvis");
        needed.push_back(a);
      }
  std::sort(needed.begin(), needed.end());  // a parent precedes its children (Skeleton)
  needed.erase(std::unique(needed.begin(), needed.end()), needed.end());
  for (int j : needed) {
    const Joint& joint = sk.joint(j);
    const double* v = model.template_frame.data() + sk.first_channel(j);
    Link link{j,
              joint.parent,
              nullptr,
              0,
              Eigen::Quaterniond(local_rotation(joint, v)),
              local_translation(joint, v)};
    for (Chain c : kAllChains) {
      const std::vector<int>& chain = model.chains.chain(c);
      const auto at = std::find(chain.begin(), chain.end(), j);
      if (at != chain.end()) {
        link.signal = &walk.chains[c];
        link.row = 3 * static_cast<Eigen::Index>(at - chain.begin());
      }
    }
    links_.push_back(link);
  }
}

void LegKinematics::pose(Eigen::Index t) {
  const auto p = static_cast<std::size_t>(pelvis_);
  position_[p] = walk_.pelvis_position.col(t) / meters_per_unit_;
  rotation_[p] =
      pelvis_world_rotation(walk_.heading_rad(t), Eigen::Vector3d(walk_.pelvis_rotation.col(t)));
  for (const Link& l : links_) {
    const auto j = static_cast<std::size_t>(l.joint), parent = static_cast<std::size_t>(l.parent);
    const Eigen::Quaterniond local =
        l.signal ? exp_map(Eigen::Vector3d(l.signal->block<3, 1>(l.row, t))) : l.fixed;
    position_[j] = position_[parent] + rotation_[parent] * l.translation;
    rotation_[j] = (rotation_[parent] * local).normalized();
  }
}

}  // namespace locoid
