/// @file
/// A hand-made locomotion model whose cascade has a closed-form output, for the synthesis and
/// baseline tests: every sub-model has one state (two for the zig-zag oscillator) and gains
/// chosen so that each output is a short formula (see the comments on each sub-model).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::test {

inline constexpr double kTinyFrameTime = 1.0 / 30.0;
/// Joints per chain (right leg, left leg, spine, right arm, left arm): 3 exp-map rows each.
inline constexpr std::array<Eigen::Index, 5> kTinyChainJoints = {2, 2, 3, 2, 2};
inline constexpr int kTinyLowerNeck = 1;  ///< position of the lower neck in the spine chain
/// The zig-zag oscillator's angle per frame: the stride frequency 0.9 Hz at 30 fps.
inline constexpr double kTinyZigzagRad = 2 * std::numbers::pi * 0.9 * kTinyFrameTime;
inline constexpr double kTinyPsPole = 0.5;     ///< PS: x+ = 0.5 x + (forward speed - 1)
inline constexpr double kTinyChainPole = 0.2;  ///< S1..S5: x+ = 0.2 x (a decaying start)
inline constexpr double kTinySpeedMean = 1.0, kTinyHeightMean = 0.9;

/// The model. Outputs (c: centred input u - u_mean, x: state):
///   preprocessing (n 2, m 0): X_tilde = (x_1, 0.02, 0), x+ = rotation by kTinyZigzagRad of x;
///   PS (n 1, m 4): pelvis rotation = (x + 0.01, 0.02, 0.1 c_height + 0.03);
///   S1..S3 (row r of chain k = 0, 1, 2): y_r = 0.5 x + (0.1 (r + 1) + 0.01 k) c_0 + 0.001 r;
///   S4, S5: y = (0.5 x + c, 0.5 x + 2 c) stacked (the lower neck's rotation, then twice it).
inline LocomotionModel tiny_model() {
  LocomotionModel m;
  m.frame_time_s = kTinyFrameTime;
  m.step_frequency_hz = 1.8;
  m.cutoff_hz = kCutoffPerStepFrequency * m.step_frequency_hz;
  m.lower_neck = kTinyLowerNeck;
  const auto set =
      [&m](SubModelId id, StateSpaceModel model, Eigen::VectorXd u_mean, Eigen::VectorXd y_mean) {
        SubModel& s = m.sub(id);
        s.model = std::move(model);
        s.operating_point = {std::move(u_mean), std::move(y_mean)};
        s.block_rows = 3;
      };
  {
    const double c = std::cos(kTinyZigzagRad), s = std::sin(kTinyZigzagRad);
    Eigen::MatrixXd A(2, 2), C = Eigen::MatrixXd::Zero(3, 2);
    A << c, -s, s, c;
    C(0, 0) = 1;
    set(SubModelId::kPreprocessing,
        {A, Eigen::MatrixXd(2, 0), C, Eigen::MatrixXd(3, 0)},
        Eigen::VectorXd(0),
        Eigen::Vector3d(0, 0.02, 0));
  }
  {
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(1, 4), C = Eigen::MatrixXd::Zero(3, 1),
                    D = Eigen::MatrixXd::Zero(3, 4);
    B(0, 2) = 1;  // forward velocity (heading frame z)
    C(0, 0) = 1;
    D(2, 3) = 0.1;  // height
    set(SubModelId::kPs,
        {Eigen::MatrixXd::Constant(1, 1, kTinyPsPole), B, C, D},
        Eigen::Vector4d(0, 0, kTinySpeedMean, kTinyHeightMean),
        Eigen::Vector3d(0.01, 0.02, 0.03));
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const Eigen::Index p = 3 * kTinyChainJoints[c];
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(p, 3);
    Eigen::VectorXd y_mean(p);
    for (Eigen::Index r = 0; r < p; ++r) {
      D(r, 0) = 0.1 * static_cast<double>(r + 1) + 0.01 * static_cast<double>(c);
      y_mean(r) = 0.001 * static_cast<double>(r);
    }
    set(static_cast<SubModelId>(static_cast<std::size_t>(SubModelId::kS1) + c),
        {Eigen::MatrixXd::Constant(1, 1, kTinyChainPole),
         Eigen::MatrixXd::Zero(1, 3),
         Eigen::MatrixXd::Constant(p, 1, 0.5),
         D},
        Eigen::VectorXd::Zero(3),
        y_mean);
  }
  for (std::size_t c = 3; c < 5; ++c) {
    Eigen::MatrixXd D(6, 3);
    D << Eigen::Matrix3d::Identity(), 2 * Eigen::Matrix3d::Identity();
    set(static_cast<SubModelId>(static_cast<std::size_t>(SubModelId::kS1) + c),
        {Eigen::MatrixXd::Constant(1, 1, kTinyChainPole),
         Eigen::MatrixXd::Zero(1, 3),
         Eigen::MatrixXd::Constant(6, 1, 0.5),
         D},
        Eigen::VectorXd::Zero(3),
        Eigen::VectorXd::Zero(6));
  }
  return m;
}

/// A straight walk at `speed` (m/s) and `height` (m) along the heading theta (world direction
/// R_y(theta) (0, 0, 1) = (sin theta, 0, cos theta)), starting at the origin.
inline Eigen::Matrix3Xd straight_path(Eigen::Index frames,
                                      double theta,
                                      double speed,
                                      double height) {
  Eigen::Matrix3Xd X(3, frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double d = speed * kTinyFrameTime * static_cast<double>(t);
    X.col(t) << d * std::sin(theta), height, d * std::cos(theta);
  }
  return X;
}

}  // namespace locoid::test
