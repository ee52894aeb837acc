#include "reference/locomotion/warmup_past.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/locomotion/gait_signals.hpp"

namespace locoid {
namespace {

// Room for k frames of past in front of the trajectory, the trajectory itself at index k.
PelvisTrajectory with_room(const Eigen::Matrix3Xd& X,
                           const Eigen::VectorXd& theta,
                           Eigen::Index k) {
  PelvisTrajectory e{Eigen::Matrix3Xd(3, X.cols() + k), Eigen::VectorXd(theta.size() + k)};
  e.position.rightCols(X.cols()) = X;
  e.heading_rad.tail(theta.size()) = theta;
  return e;
}

}  // namespace

Eigen::Index warmup_frames(const LocomotionModel& model, WalkDriver driver) {
  const WarmupTuning& w = model.tuning.warmup;
  const double strides = driver == WalkDriver::kCapturedPelvis ? w.pelvis_strides : w.path_strides;
  return std::lround(strides * static_cast<double>(stride_frames(model)));
}

PelvisTrajectory reflected_past(const Eigen::Matrix3Xd& X,
                                const Eigen::VectorXd& theta,
                                Eigen::Index k) {
  PelvisTrajectory e = with_room(X, theta, k);
  for (Eigen::Index j = 0; j < k; ++j) {
    e.position.col(j) = 2 * X.col(0) - X.col(k - j);
    e.position(1, j) = X(1, k - j);
    e.heading_rad(j) = theta(k - j);
  }
  return e;
}

Eigen::Index repeating_lag(const Eigen::Matrix3Xd& X,
                           const Eigen::VectorXd& theta,
                           double frame_time_s,
                           Eigen::Index stride_frames,
                           const WarmupTuning& tuning) {
  const Eigen::MatrixXd u = pelvis_motion_inputs(X, theta, frame_time_s);
  const Eigen::Index N = u.cols();
  const Eigen::Index shortest = std::max<Eigen::Index>(
      2, std::lround(tuning.shortest_lag_strides * static_cast<double>(stride_frames)));
  const Eigen::Index longest =
      std::lround(tuning.longest_lag_strides * static_cast<double>(stride_frames));
  Eigen::Index best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (Eigen::Index T = shortest; T <= longest && 2 * T <= N; ++T) {
    const double cost = (u.leftCols(T) - u.middleCols(T, T)).squaredNorm() / static_cast<double>(T);
    if (cost < best_cost) {
      best_cost = cost;
      best = T;
    }
  }
  return best;
}

PelvisTrajectory periodic_past(const Eigen::Matrix3Xd& X,
                               const Eigen::VectorXd& theta,
                               Eigen::Index k,
                               Eigen::Index T) {
  PelvisTrajectory e = with_room(X, theta, k);
  const double turn = theta(0) - theta(T);
  const Eigen::Matrix3d yaw = heading_rotation(turn);
  // g maps frame i onto frame i - T for every i, so frame -j is g of frame T - j, which is either
  // the trajectory's or a past frame already in place.
  for (Eigen::Index j = 1; j <= k; ++j) {
    const Eigen::Index later = k - j + T;
    e.position.col(k - j) = yaw * (e.position.col(later) - X.col(T)) + X.col(0);
    e.heading_rad(k - j) = e.heading_rad(later) + turn;
  }
  return e;
}

PelvisTrajectory standing_past(const Eigen::Matrix3Xd& X,
                               const Eigen::VectorXd& theta,
                               Eigen::Index k) {
  PelvisTrajectory e = with_room(X, theta, k);
  e.position.leftCols(k).colwise() = X.col(0);
  e.heading_rad.head(k).setConstant(theta(0));
  return e;
}

PelvisTrajectory captured_past(const Eigen::Matrix3Xd& X,
                               const Eigen::VectorXd& theta,
                               Eigen::Index k,
                               double frame_time_s,
                               Eigen::Index stride_frames,
                               const WarmupTuning& tuning) {
  const Eigen::Index start_frames = std::lround(tuning.start_window_s / frame_time_s) + 1;
  if (X.cols() > 1 && mean_horizontal_speed(X.leftCols(std::min(start_frames, X.cols())),
                                            frame_time_s) < kHeadingMinSpeed)
    return standing_past(X, theta, k);
  const Eigen::Index T = repeating_lag(X, theta, frame_time_s, stride_frames, tuning);
  return T > 0 ? periodic_past(X, theta, k, T) : reflected_past(X, theta, k);
}

}  // namespace locoid
