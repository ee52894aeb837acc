#include "reference/locomotion/turn_response.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "reference/rotation/rotation.hpp"
#include "reference/rotation/series.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {
namespace {

double wrapped(double d) { return std::remainder(d, 2 * std::numbers::pi); }

void expect_rows(const Eigen::MatrixXd& m, Eigen::Index rows, const char* who, const char* what) {
  if (m.rows() != rows)
    throw std::invalid_argument(std::string(who) + ": expected " + what + " of " +
                                std::to_string(rows) + " x N, got " + std::to_string(m.rows()) +
                                " rows");
}

// Each row's largest |value| over the trials' matrices (`transform` applied to each first).
template <typename Transform>
Eigen::VectorXd largest_per_row(const std::vector<Eigen::MatrixXd>& inputs,
                                Eigen::Index rows,
                                const char* who,
                                Transform transform) {
  Eigen::VectorXd limit = Eigen::VectorXd::Zero(rows);
  for (const Eigen::MatrixXd& u : inputs) {
    expect_rows(u, 2, who, "turn inputs");
    if (u.cols() > 0) limit = limit.cwiseMax(transform(u).cwiseAbs().rowwise().maxCoeff());
  }
  return limit;
}

// Each row of m clamped to [-limit, limit].
Eigen::MatrixXd clamp_rows(const Eigen::MatrixXd& m, const Eigen::VectorXd& limit) {
  Eigen::MatrixXd out = m;
  for (Eigen::Index r = 0; r < out.rows(); ++r)
    out.row(r) = out.row(r).cwiseMax(-limit(r)).cwiseMin(limit(r));
  return out;
}

}  // namespace

Eigen::MatrixXd turn_inputs(const Eigen::MatrixXd& ps_inputs,
                            const Eigen::VectorXd& heading_rad,
                            double frame_time_s) {
  const Eigen::Index n = heading_rad.size();
  if (ps_inputs.rows() != 4 || ps_inputs.cols() != n)
    throw std::invalid_argument("turn_inputs: expected PS inputs of 4 x " + std::to_string(n) +
                                ", got " + std::to_string(ps_inputs.rows()) + " x " +
                                std::to_string(ps_inputs.cols()));
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(2, n);
  if (n < 2) return out;
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Index a = t == 0 ? 0 : t - 1, b = t == n - 1 ? t : t + 1;
    out(0, t) =
        wrapped(heading_rad(b) - heading_rad(a)) / (static_cast<double>(b - a) * frame_time_s);
    out(1, t) = ps_inputs(2, t) * out(0, t);
  }
  return out;
}

Eigen::Vector2d turn_input_limit(const std::vector<Eigen::MatrixXd>& inputs) {
  return largest_per_row(
      inputs, 2, "turn_input_limit", [](const Eigen::MatrixXd& u) -> Eigen::MatrixXd { return u; });
}

Eigen::MatrixXd clamp_turn_inputs(const Eigen::MatrixXd& inputs, const Eigen::Vector2d& limit) {
  expect_rows(inputs, 2, "clamp_turn_inputs", "turn inputs");
  return clamp_rows(inputs, limit);
}

Eigen::Matrix<double, 3, 2> fit_turn_gain(const std::vector<Eigen::MatrixXd>& residuals,
                                          const std::vector<Eigen::MatrixXd>& inputs,
                                          double frame_time_s,
                                          const TurnTuning& tuning) {
  if (residuals.size() != inputs.size())
    throw std::invalid_argument("fit_turn_gain: expected one input per residual, got " +
                                std::to_string(inputs.size()) + " for " +
                                std::to_string(residuals.size()));
  Eigen::Matrix2d gram = Eigen::Matrix2d::Zero();
  double left = 0, right = 0;      // sum of omega^2 over the frames turning each way
  double left_s = 0, right_s = 0;  // seconds turning each way at min_turn_rate_rad_s or faster
  Eigen::Matrix<double, 3, 2> cross = Eigen::Matrix<double, 3, 2>::Zero();
  for (std::size_t j = 0; j < residuals.size(); ++j) {
    if (residuals[j].rows() != 3 || inputs[j].rows() != 2 ||
        residuals[j].cols() != inputs[j].cols())
      throw std::invalid_argument(
          "fit_turn_gain: trial " + std::to_string(j) + ": expected 3 x N residuals and 2 x N " +
          "inputs, got " + std::to_string(residuals[j].rows()) + " x " +
          std::to_string(residuals[j].cols()) + " and " + std::to_string(inputs[j].rows()) + " x " +
          std::to_string(inputs[j].cols()));
    gram += inputs[j] * inputs[j].transpose();
    cross += residuals[j] * inputs[j].transpose();
    for (Eigen::Index t = 0; t < inputs[j].cols(); ++t) {
      const double omega = inputs[j](0, t);
      (omega > 0 ? left : right) += omega * omega;
      if (std::abs(omega) >= tuning.min_turn_rate_rad_s)
        (omega > 0 ? left_s : right_s) += frame_time_s;
    }
  }
  if (std::min(left_s, right_s) < tuning.min_turn_s) return Eigen::Matrix<double, 3, 2>::Zero();
  // The eigenvalues of the symmetric 2 x 2 [a b; b c]: (a + c) / 2 +- hypot((a - c) / 2, b).
  const double mid = 0.5 * (gram(0, 0) + gram(1, 1));
  const double radius = std::hypot(0.5 * (gram(0, 0) - gram(1, 1)), gram(0, 1));
  if (!(mid + radius > 0) || mid - radius < 1e-8 * (mid + radius))
    return Eigen::Matrix<double, 3, 2>::Zero();
  if (std::min(left, right) < tuning.balance * (left + right))
    return Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Matrix<double, 3, 2> gain = gram.ldlt().solve(cross.transpose()).transpose();
  // Each row (pitch, yaw, roll) is kept where it explains tuning.min_explained of the residual's
  // variance about its mean over all frames: 1 - SSE / SST >= the bound.
  Eigen::Vector3d sse = Eigen::Vector3d::Zero(), sum = Eigen::Vector3d::Zero(),
                  sum_sq = Eigen::Vector3d::Zero();
  double frames = 0;
  for (std::size_t j = 0; j < residuals.size(); ++j) {
    sse += (residuals[j] - gain * inputs[j]).rowwise().squaredNorm();
    sum += residuals[j].rowwise().sum();
    sum_sq += residuals[j].rowwise().squaredNorm();
    frames += static_cast<double>(residuals[j].cols());
  }
  const Eigen::Vector3d sst = sum_sq - sum.cwiseAbs2() / frames;
  for (Eigen::Index r = 0; r < 3; ++r)
    if (!(sse(r) <= (1 - tuning.min_explained) * sst(r))) gain.row(r).setZero();
  return gain;
}

Eigen::Vector3d turn_response_limit(const Eigen::Matrix<double, 3, 2>& gain,
                                    const std::vector<Eigen::MatrixXd>& inputs) {
  return largest_per_row(
      inputs, 3, "turn_response_limit", [&](const Eigen::MatrixXd& u) -> Eigen::MatrixXd {
        return gain * u;
      });
}

Eigen::MatrixXd clamp_turn_response(const Eigen::MatrixXd& response, const Eigen::Vector3d& limit) {
  expect_rows(response, 3, "clamp_turn_response", "a response");
  return clamp_rows(response, limit);
}

void turn_hips_back(const LocomotionModel& model,
                    const Eigen::MatrixXd& ps_rotation,
                    const Eigen::MatrixXd& turned_rotation,
                    ChainSignals& chains) {
  const Pose rest = forward_kinematics(model.skeleton, model.template_frame);
  const auto at = [](int j) { return static_cast<std::size_t>(j); };
  for (Chain leg : {Chain::kRightLeg, Chain::kLeftLeg}) {
    const std::vector<int>& joints = model.chains.chain(leg);
    if (joints.empty()) continue;
    const int parent = model.skeleton.joint(joints.front()).parent;
    const Eigen::Quaterniond M =
        rest.world_q[at(model.chains.pelvis)].conjugate() * rest.world_q[at(parent)];
    Eigen::MatrixXd& chain = chains[leg];
    for (Eigen::Index t = 0; t < chain.cols(); ++t) {
      const Eigen::Vector3d hip = chain.block<3, 1>(0, t);
      const Eigen::Quaterniond back = exp_map(Eigen::Vector3d(turned_rotation.col(t))).conjugate() *
                                      exp_map(Eigen::Vector3d(ps_rotation.col(t)));
      chain.block<3, 1>(0, t) =
          unwrap_exp_map(log_map((M.conjugate() * back * M * exp_map(hip)).normalized()), hip);
    }
  }
}

}  // namespace locoid
