/// @file
/// The walker's joint rotations as functions of the gait phase (internal to the walker, exposed
/// for its tests). Each leg curve is a four-harmonic Fourier series of the leg's own phase
/// (0 = its heel strike, toe-off at 60 % of the cycle), least-squares fitted to a typical
/// sagittal gait curve (Winter, "Biomechanics and motor control of human movement", ch. on
/// gait kinematics: hip flexion +30 at heel strike to -18 at push-off, knee two bumps of 18 and
/// 60 deg, ankle plantarflexion -12 at toe-off and dorsiflexion +11 in late stance).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "reference/skeleton/skeleton.hpp"

namespace locoid::synthetic {

/// c0 + sum_k a_k cos(k theta) + b_k sin(k theta), k = 1..4, in degrees.
struct Harmonics {
  double c0 = 0;
  std::array<double, 4> a{}, b{};
  double operator()(double theta) const;
};

/// The leg curves, each of the leg's own phase, degrees.
struct LegCurves {
  Harmonics hip_flexion, knee_flexion, ankle_dorsiflexion, toe_extension, hip_adduction;
};
/// The fitted curves above.
const LegCurves& leg_curves();

/// Slow noise on one joint axis: offset + amplitude sin(2 pi frequency t + phase), degrees.
struct NoiseWave {
  double offset_deg = 0, amplitude_deg = 0, frequency_hz = 0, phase_rad = 0;
};

/// What varies between trials besides speed and path.
struct GaitShape {
  double leg_scale = 1.0;  ///< multiplies hip flexion and pelvis rotation (sets the step length)
  double arm_scale = 1.0;  ///< multiplies the arm swing
  /// per canonical joint, per axis (X, Y, Z); empty = no noise.
  std::vector<std::array<NoiseWave, 3>> noise;
};

/// Draws the noise of `joints` joints: offsets N(0, noise_deg / 2), waves of N(0, noise_deg)
/// amplitude at 0.05..0.4 Hz.
std::vector<std::array<NoiseWave, 3>> draw_gait_noise(int joints,
                                                      double noise_deg,
                                                      std::uint64_t seed);

/// Local rotations parent_R_joint of every joint of canonical_skeleton() at gait phase
/// `phase_rad` (0 = right heel strike) and time t_s (for the noise). The pelvis entry is its
/// oscillation only (tilt, obliquity, rotation in the walking frame); the heading is the
/// walker's. The neck and head cancel the pelvis and spine rotation (head stabilisation).
std::vector<Eigen::Quaterniond> gait_rotations(const Skeleton& canonical,
                                               double phase_rad,
                                               double t_s,
                                               const GaitShape& shape);

}  // namespace locoid::synthetic
