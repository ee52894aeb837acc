#include "reference/skeleton/motion_ops.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace locoid {

namespace {

void check_motion(const Skeleton& s, const Motion& m, const char* who) {
  if (m.values.cols() != s.channel_count())
    throw std::invalid_argument(std::string(who) + ": expected a motion with " +
                                std::to_string(s.channel_count()) + " channels, got " +
                                std::to_string(m.values.cols()));
}

// Columns of a joint's rotation channels, in channel order.
std::vector<int> rotation_columns(const Skeleton& s, int j) {
  std::vector<int> cols;
  const Joint& joint = s.joint(j);
  for (std::size_t i = 0; i < joint.channels.size(); ++i)
    if (is_rotation(joint.channels[i])) cols.push_back(s.first_channel(j) + static_cast<int>(i));
  return cols;
}
}  // namespace

void scale_positions(const Skeleton& s, Motion& m, double factor) {
  check_motion(s, m, "scale_positions");
  for (int j = 0; j < s.size(); ++j)
    for (std::size_t i = 0; i < s.joint(j).channels.size(); ++i)
      if (!is_rotation(s.joint(j).channels[i]))
        m.values.col(s.first_channel(j) + static_cast<int>(i)) *= factor;
}

Motion time_window(const Motion& motion, double start_s, double end_s) {
  const double dt = motion.frame_time_s;
  const double duration = dt * static_cast<double>(std::max(motion.frames() - 1, 0));
  const auto refuse = [&](const std::string& got) {
    throw std::invalid_argument(
        "time window: expected 0 <= START < END seconds spanning at least "
        "two frames of a motion of " +
        std::to_string(duration) + " s (" + std::to_string(motion.frames()) + " frames), got " +
        got);
  };
  if (!(std::isfinite(start_s) && std::isfinite(end_s) && start_s >= 0 && start_s < end_s &&
        start_s <= duration))
    refuse("START " + std::to_string(start_s) + ", END " + std::to_string(end_s));
  // Times on a frame up to rounding: 3.8 s at 120 fps is frame 456 whether 3.8 / dt gives
  // 455.9999999 or 456.0000001. Both are within the motion before the casts.
  const double tolerance = 1e-9;
  const int first = static_cast<int>(std::ceil(start_s / dt - tolerance));
  const int last = static_cast<int>(std::floor(std::min(end_s, duration) / dt + tolerance));
  if (last - first < 1)
    refuse("START " + std::to_string(start_s) + " s, which leaves " +
           std::to_string(std::max(last - first + 1, 0)) + " frame(s)");
  Motion out;
  out.frame_time_s = dt;
  out.values = motion.values.middleRows(first, last - first + 1);
  return out;
}

Motion resample(const Skeleton& s, const Motion& m, double frame_time_s) {
  check_motion(s, m, "resample");
  if (!std::isfinite(frame_time_s) || frame_time_s <= 0)
    throw std::invalid_argument("resample: expected a frame time > 0 s, got " +
                                std::to_string(frame_time_s));
  Motion out;
  out.frame_time_s = frame_time_s;
  if (m.frames() <= 1) {
    out.values = m.values;
    return out;
  }
  const double duration = (m.frames() - 1) * m.frame_time_s;
  const double steps = std::floor(duration / frame_time_s + 1e-9);
  if (!(steps < 1e8))
    throw std::invalid_argument("resample: expected at most 1e8 output frames, got " +
                                std::to_string(steps + 1) + " (hint: check the frame time)");
  const int n = static_cast<int>(steps) + 1;
  out.values.resize(n, m.values.cols());
  // Linear interpolation of every column first; rotations of full 3-axis joints are redone.
  std::vector<int> lo(static_cast<std::size_t>(n));
  std::vector<double> u(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double x = k * frame_time_s / m.frame_time_s;
    int i = std::min(static_cast<int>(std::floor(x)), m.frames() - 2);
    lo[static_cast<std::size_t>(k)] = i;
    u[static_cast<std::size_t>(k)] = std::clamp(x - i, 0.0, 1.0);
    out.values.row(k) = (1 - u[static_cast<std::size_t>(k)]) * m.values.row(i) +
                        u[static_cast<std::size_t>(k)] * m.values.row(i + 1);
  }
  for (int j = 0; j < s.size(); ++j) {
    const auto order = rotation_order(s.joint(j));
    if (!order) continue;
    const std::vector<int> cols = rotation_columns(s, j);
    auto angles = [&](const Eigen::MatrixXd& v, int f) -> Eigen::Vector3d {
      return Eigen::Vector3d(v(f, cols[0]), v(f, cols[1]), v(f, cols[2])) * kDegToRad;
    };
    for (int k = 0; k < n; ++k) {
      const int i = lo[static_cast<std::size_t>(k)];
      const Eigen::Quaterniond q0(to_matrix(EulerAngles{*order, angles(m.values, i)}));
      const Eigen::Quaterniond q1(to_matrix(EulerAngles{*order, angles(m.values, i + 1)}));
      const Eigen::Matrix3d R = q0.slerp(u[static_cast<std::size_t>(k)], q1).toRotationMatrix();
      const Eigen::Vector3d ref = angles(out.values, k);  // linear interpolation of the angles
      const Eigen::Vector3d e = to_euler_closest(R, *order, ref).angles_rad / kDegToRad;
      for (int c = 0; c < 3; ++c) out.values(k, cols[static_cast<std::size_t>(c)]) = e[c];
    }
  }
  return out;
}

void set_rotation_order(Skeleton& s, Motion& m, EulerOrder order) {
  check_motion(s, m, "set_rotation_order");
  if (!is_tait_bryan(order))
    throw std::invalid_argument(
        "set_rotation_order: expected a Tait-Bryan order (three distinct "
        "axes, e.g. ZXY), got " +
        std::string(to_string(order)) + " (hint: BVH cannot name one axis twice in a joint)");
  Eigen::MatrixXd values(m.frames(), s.channel_count());
  Skeleton result = s;
  std::vector<std::pair<int, int>> copy;  // (old column, new column) for untouched channels
  for (int j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joint(j);
    const auto old_order = rotation_order(joint);
    if (!old_order) continue;
    std::vector<Channel> channels;
    for (Channel c : joint.channels)
      if (!is_rotation(c)) channels.push_back(c);
    for (int axis : euler_axes(order))
      channels.push_back(static_cast<Channel>(static_cast<int>(Channel::kXrotation) + axis));
    result.set_channels(j, channels);
  }
  for (int j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joint(j);
    const auto old_order = rotation_order(joint);
    const int c_old = s.first_channel(j), c_new = result.first_channel(j);
    if (!old_order) {
      for (std::size_t i = 0; i < joint.channels.size(); ++i)
        values.col(c_new + static_cast<int>(i)) = m.values.col(c_old + static_cast<int>(i));
      continue;
    }
    int w = 0;
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
      if (!is_rotation(joint.channels[i]))
        values.col(c_new + w++) = m.values.col(c_old + static_cast<int>(i));
    const std::vector<int> cols = rotation_columns(s, j);
    Eigen::Vector3d prev = Eigen::Vector3d::Zero();
    for (int f = 0; f < m.frames(); ++f) {
      const Eigen::Vector3d a(m.values(f, cols[0]), m.values(f, cols[1]), m.values(f, cols[2]));
      const Eigen::Matrix3d R = to_matrix(EulerAngles{*old_order, a * kDegToRad});
      const Eigen::Vector3d e =
          (f == 0 ? to_euler(R, order) : to_euler_closest(R, order, prev)).angles_rad;
      prev = e;
      for (int c = 0; c < 3; ++c) values(f, c_new + w + c) = e[c] / kDegToRad;
    }
  }
  s = std::move(result);
  m.values = std::move(values);
}

}  // namespace locoid
