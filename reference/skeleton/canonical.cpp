#include "reference/skeleton/chains.hpp"

namespace locoid {

Skeleton canonical_skeleton() {
  using C = Channel;
  const std::vector<Channel> rot = {C::kZrotation, C::kXrotation, C::kYrotation};
  Skeleton s;
  auto add = [&](const char* name,
                 const char* parent,
                 Eigen::Vector3d offset,
                 std::optional<Eigen::Vector3d> end = std::nullopt) {
    Joint j;
    j.name = name;
    j.parent = parent ? *s.find(parent) : -1;
    j.offset = offset;
    j.channels = rot;
    j.end_site = end;
    s.add_joint(std::move(j));
  };
  Joint pelvis;
  pelvis.name = "pelvis";
  pelvis.offset = Eigen::Vector3d(0, 0.95, 0);
  pelvis.channels = {
      C::kXposition, C::kYposition, C::kZposition, C::kZrotation, C::kXrotation, C::kYrotation};
  s.add_joint(pelvis);
  for (const double side : {-1.0, 1.0}) {  // right leg (-X) first, chain 1
    const bool left = side > 0;
    add(left ? "left_hip" : "right_hip", "pelvis", {side * 0.09, -0.06, 0});
    add(left ? "left_knee" : "right_knee", left ? "left_hip" : "right_hip", {0, -0.40, 0});
    add(left ? "left_ankle" : "right_ankle", left ? "left_knee" : "right_knee", {0, -0.40, 0});
    add(left ? "left_toe" : "right_toe",
        left ? "left_ankle" : "right_ankle",
        {0, -0.07, 0.13},
        Eigen::Vector3d(0, 0, 0.05));
  }
  add("lower_back", "pelvis", {0, 0.10, 0});
  add("spine", "lower_back", {0, 0.12, 0});
  add("chest", "spine", {0, 0.12, 0});
  add("lower_neck", "chest", {0, 0.14, 0});
  add("upper_neck", "lower_neck", {0, 0.06, 0});
  add("head", "upper_neck", {0, 0.08, 0}, Eigen::Vector3d(0, 0.16, 0));
  for (const double side : {-1.0, 1.0}) {
    const bool left = side > 0;
    add(left ? "left_clavicle" : "right_clavicle", "chest", {side * 0.03, 0.11, 0});
    add(left ? "left_shoulder" : "right_shoulder",
        left ? "left_clavicle" : "right_clavicle",
        {side * 0.15, 0, 0});
    add(left ? "left_elbow" : "right_elbow",
        left ? "left_shoulder" : "right_shoulder",
        {side * 0.28, 0, 0});
    add(left ? "left_wrist" : "right_wrist",
        left ? "left_elbow" : "right_elbow",
        {side * 0.25, 0, 0},
        Eigen::Vector3d(side * 0.08, 0, 0));
  }
  return s;
}

}  // namespace locoid
