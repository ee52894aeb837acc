#include "reference/locomotion/gait_signals.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/lowpass.hpp"
#include "reference/rotation/rotation.hpp"
#include "reference/rotation/series.hpp"

namespace locoid {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Continuous exp-map signal (3 x N) of a rotation sequence, its first frame on the branch
// nearest `reference` when there is one.
Eigen::Matrix3Xd exp_map_signal(std::vector<Eigen::Quaterniond>& q,
                                const Eigen::Vector3d* reference) {
  make_sign_continuous(q);
  const std::vector<Eigen::Vector3d> v = exp_map_series(q);
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t t = 0; t < v.size(); ++t) {
    const auto i = static_cast<Eigen::Index>(t);
    if (reference == nullptr)
      out.col(i) = v[t];
    else
      out.col(i) = unwrap_exp_map(v[t], t == 0 ? *reference : Eigen::Vector3d(out.col(i - 1)));
  }
  return out;
}

// Derivative along the columns: central differences inside, one-sided at the ends.
Eigen::Matrix3Xd time_derivative(const Eigen::Matrix3Xd& X, double frame_time_s) {
  const Eigen::Index N = X.cols();
  Eigen::Matrix3Xd V = Eigen::Matrix3Xd::Zero(3, N);
  if (N < 2) return V;
  for (Eigen::Index t = 1; t + 1 < N; ++t)
    V.col(t) = (X.col(t + 1) - X.col(t - 1)) / (2 * frame_time_s);
  V.col(0) = (X.col(1) - X.col(0)) / frame_time_s;
  V.col(N - 1) = (X.col(N - 1) - X.col(N - 2)) / frame_time_s;
  return V;
}

// Columns of a joint's rotation channels, in channel order (the order of its Euler angles).
std::vector<int> rotation_columns(const Skeleton& skeleton, int joint) {
  std::vector<int> columns;
  const Joint& j = skeleton.joint(joint);
  for (std::size_t i = 0; i < j.channels.size(); ++i)
    if (is_rotation(j.channels[i]))
      columns.push_back(skeleton.first_channel(joint) + static_cast<int>(i));
  return columns;
}

void check_three_axes(const Skeleton& skeleton, int joint, const std::string& who) {
  if (!rotation_order(skeleton.joint(joint)))
    throw std::invalid_argument(who + ": joint '" + skeleton.joint(joint).name +
                                "': expected three rotation channels about distinct axes, got " +
                                std::to_string(rotation_columns(skeleton, joint).size()) +
                                " (hint: the locomotion model drives every chain joint with a "
                                "full 3-D rotation; convert the file with 'locoid bvh convert')");
}

}  // namespace

Eigen::Matrix3d heading_rotation(double theta_rad) { return axis_rotation(1, theta_rad); }

Eigen::Quaterniond pelvis_world_rotation(double theta_rad, const Eigen::Vector3d& exp_map_v) {
  return Eigen::Quaterniond(heading_rotation(theta_rad)) * exp_map(exp_map_v);
}

PathSplit split_pelvis_path(const Eigen::Matrix3Xd& X,
                            double cutoff_hz,
                            double frame_time_s,
                            const std::string& who) {
  PathSplit split;
  split.smooth = zero_phase_lowpass(X, cutoff_hz, frame_time_s);
  const Eigen::Matrix3Xd V = time_derivative(split.smooth, frame_time_s);
  const Eigen::Index N = X.cols();
  // theta = atan2(v_x, v_z): R_y(theta) (0, 0, 1) = (sin theta, 0, cos theta) = v / |v|.
  std::vector<double> theta(static_cast<std::size_t>(N), std::nan(""));
  Eigen::Index first_moving = -1;
  double fastest = 0;
  for (Eigen::Index t = 0; t < N; ++t) {
    const double speed = std::hypot(V(0, t), V(2, t));
    fastest = std::max(fastest, speed);
    if (speed >= kHeadingMinSpeed) {
      theta[static_cast<std::size_t>(t)] = std::atan2(V(0, t), V(2, t));
      if (first_moving < 0) first_moving = t;
    }
  }
  if (first_moving < 0)
    throw std::invalid_argument(
        who + ": expected a walk, but the smoothed pelvis path never moves faster than " +
        std::to_string(kHeadingMinSpeed) + " m/s (fastest " + std::to_string(fastest) +
        " m/s) (hint: the heading comes from the path's tangent; give captures of walking)");
  split.heading_rad.resize(N);
  double previous = theta[static_cast<std::size_t>(first_moving)];
  for (Eigen::Index t = 0; t < N; ++t) {
    double value = theta[static_cast<std::size_t>(t)];
    if (std::isnan(value)) {
      value = previous;  // held (before first_moving: the first moving frame's heading)
    } else {
      value = previous + std::remainder(value - previous, 2 * std::numbers::pi);  // unwrap
    }
    split.heading_rad(t) = previous = value;
  }
  split.zigzag_local.resize(3, N);
  for (Eigen::Index t = 0; t < N; ++t)
    split.zigzag_local.col(t) =
        heading_rotation(split.heading_rad(t)).transpose() * (X.col(t) - split.smooth.col(t));
  return split;
}

Eigen::MatrixXd pelvis_motion_inputs(const Eigen::Matrix3Xd& X,
                                     const Eigen::VectorXd& heading_rad,
                                     double frame_time_s) {
  const Eigen::Matrix3Xd V = time_derivative(X, frame_time_s);
  Eigen::MatrixXd u(4, X.cols());
  for (Eigen::Index t = 0; t < X.cols(); ++t) {
    u.col(t).head<3>() = heading_rotation(heading_rad(t)).transpose() * V.col(t);
    u(3, t) = X(1, t);
  }
  return u;
}

int lower_neck_position(const Skeleton& skeleton, const ChainAssignment& chains) {
  const std::vector<int>& arm = chains.chain(Chain::kRightArm);
  const std::vector<int>& spine = chains.chain(Chain::kSpine);
  if (!arm.empty()) {
    const int branch = skeleton.joint(arm.front()).parent;
    for (std::size_t i = 0; i < spine.size(); ++i)
      if (skeleton.joint(spine[i]).parent == branch) return static_cast<int>(i);
  }
  throw std::invalid_argument(
      "locomotion: no lower neck: expected a spine joint that is a sibling of the arms' first "
      "joints, found none (hint: S4 and S5 are driven by the lower-neck rotation; check the "
      "chains with 'locoid bvh info')");
}

void check_drivable(const Skeleton& skeleton,
                    const ChainAssignment& chains,
                    const std::string& who) {
  const Joint& pelvis = skeleton.joint(chains.pelvis);
  std::array<bool, 3> has_position = {false, false, false};
  for (Channel c : pelvis.channels)
    if (!is_rotation(c)) has_position[static_cast<std::size_t>(channel_axis(c))] = true;
  if (!(has_position[0] && has_position[1] && has_position[2]))
    throw std::invalid_argument(who + ": pelvis '" + pelvis.name +
                                "': expected Xposition, Yposition and Zposition channels, got " +
                                std::to_string(pelvis.channels.size()) +
                                " channels (hint: the model moves the character by its pelvis)");
  check_three_axes(skeleton, chains.pelvis, who);
  for (Chain c : kAllChains)
    for (int j : chains.chain(c)) check_three_axes(skeleton, j, who);
  lower_neck_position(skeleton, chains);
}

GaitSignals extract_gait_signals(const Skeleton& skeleton,
                                 const ChainAssignment& chains,
                                 const Motion& motion,
                                 double meters_per_unit,
                                 double cutoff_hz,
                                 const std::string& who,
                                 const ExpMapReference* reference) {
  return extract_gait_signals(pose_pelvis({who, skeleton, motion}, chains.pelvis),
                              chains,
                              meters_per_unit,
                              cutoff_hz,
                              who,
                              reference);
}

GaitSignals extract_gait_signals(const PreparedCapture& capture,
                                 const ChainAssignment& chains,
                                 double meters_per_unit,
                                 double cutoff_hz,
                                 const std::string& who,
                                 const ExpMapReference* reference) {
  const Skeleton& skeleton = capture.capture.skeleton;
  const Motion& motion = capture.capture.motion;
  const int N = motion.frames();
  GaitSignals g;
  g.pelvis_position = capture.pelvis_position * meters_per_unit;
  std::vector<Eigen::Quaterniond> pelvis_q = capture.pelvis_rotation;
  std::vector<std::vector<Eigen::Quaterniond>> local_q(static_cast<std::size_t>(skeleton.size()));
  for (auto& q : local_q) q.resize(static_cast<std::size_t>(N));
  for (int t = 0; t < N; ++t) {
    const std::vector<Eigen::Quaterniond> local =
        local_rotations(skeleton, motion.values.row(t).transpose());
    for (std::size_t j = 0; j < local.size(); ++j)
      local_q[j][static_cast<std::size_t>(t)] = local[j];
  }
  g.path = split_pelvis_path(g.pelvis_position, cutoff_hz, motion.frame_time_s, who);
  for (int t = 0; t < N; ++t)
    pelvis_q[static_cast<std::size_t>(t)] =
        Eigen::Quaterniond(heading_rotation(g.path.heading_rad(t)).transpose()) *
        pelvis_q[static_cast<std::size_t>(t)];
  g.pelvis_rotation = exp_map_signal(pelvis_q, reference ? &reference->pelvis : nullptr);
  for (Chain c : kAllChains) {
    const std::vector<int>& joints = chains.chain(c);
    Eigen::MatrixXd& s = g.chains[c];
    s.resize(3 * static_cast<Eigen::Index>(joints.size()), N);
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const auto row = 3 * static_cast<Eigen::Index>(i);
      Eigen::Vector3d ref = Eigen::Vector3d::Zero();
      if (reference != nullptr) ref = reference->chains[c].segment<3>(row);
      s.middleRows(row, 3) =
          exp_map_signal(local_q[static_cast<std::size_t>(joints[i])], reference ? &ref : nullptr);
    }
  }
  return g;
}

Motion compose_motion(const Skeleton& skeleton,
                      const ChainAssignment& chains,
                      const Eigen::VectorXd& template_frame,
                      double meters_per_unit,
                      double frame_time_s,
                      const Eigen::Matrix3Xd& pelvis_position,
                      const Eigen::VectorXd& heading_rad,
                      const Eigen::Matrix3Xd& pelvis_rotation,
                      const ChainSignals& chain_signals) {
  const Eigen::Index N = pelvis_position.cols();
  Motion motion;
  motion.frame_time_s = frame_time_s;
  motion.values = template_frame.transpose().replicate(N, 1);
  // The pelvis's parent (a static root, if any) as the template places it.
  Eigen::Matrix3d world_R_parent = Eigen::Matrix3d::Identity();
  Eigen::Vector3d world_p_parent = Eigen::Vector3d::Zero();
  const int parent = skeleton.joint(chains.pelvis).parent;
  if (parent >= 0) {
    const Pose rest = forward_kinematics(skeleton, template_frame);
    world_R_parent = rest.world_q[static_cast<std::size_t>(parent)].toRotationMatrix();
    world_p_parent = rest.world_p[static_cast<std::size_t>(parent)];
  }
  // Writes a joint's local rotation in its own order, continuing its previous angles.
  struct Driven {
    int joint;
    std::vector<int> columns;
    EulerOrder order;
    Eigen::Vector3d previous_rad;
  };
  const auto driven = [&](int joint) {
    Driven d{joint, rotation_columns(skeleton, joint), *rotation_order(skeleton.joint(joint)), {}};
    for (int k = 0; k < 3; ++k)
      d.previous_rad[k] = template_frame(d.columns[static_cast<std::size_t>(k)]) * kRadPerDeg;
    return d;
  };
  const auto write = [&](Driven& d, Eigen::Index t, const Eigen::Matrix3d& R) {
    const EulerAngles e = to_euler_closest(R, d.order, d.previous_rad);
    d.previous_rad = e.angles_rad;
    for (int k = 0; k < 3; ++k)
      motion.values(t, d.columns[static_cast<std::size_t>(k)]) = e.angles_rad[k] / kRadPerDeg;
  };
  Driven pelvis = driven(chains.pelvis);
  std::vector<std::pair<Driven, const Eigen::MatrixXd*>> limbs;
  std::vector<Eigen::Index> limb_rows;
  for (Chain c : kAllChains) {
    const std::vector<int>& joints = chains.chain(c);
    for (std::size_t i = 0; i < joints.size(); ++i) {
      limbs.emplace_back(driven(joints[i]), &chain_signals[c]);
      limb_rows.push_back(3 * static_cast<Eigen::Index>(i));
    }
  }
  const Joint& pelvis_joint = skeleton.joint(chains.pelvis);
  for (Eigen::Index t = 0; t < N; ++t) {
    const Eigen::Vector3d local_p =
        world_R_parent.transpose() * (pelvis_position.col(t) / meters_per_unit - world_p_parent);
    for (std::size_t i = 0; i < pelvis_joint.channels.size(); ++i)
      if (!is_rotation(pelvis_joint.channels[i]))
        motion.values(t, skeleton.first_channel(chains.pelvis) + static_cast<int>(i)) =
            local_p[channel_axis(pelvis_joint.channels[i])];
    write(pelvis,
          t,
          world_R_parent.transpose() *
              pelvis_world_rotation(heading_rad(t), pelvis_rotation.col(t)).toRotationMatrix());
    for (std::size_t k = 0; k < limbs.size(); ++k) {
      const Eigen::Vector3d v = limbs[k].second->block<3, 1>(limb_rows[k], t);
      write(limbs[k].first, t, exp_map(v).toRotationMatrix());
    }
  }
  return motion;
}

}  // namespace locoid
