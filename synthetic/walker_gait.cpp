#include "synthetic/walker_gait.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "reference/rotation/euler.hpp"
#include "synthetic/detail/random.hpp"

namespace locoid::synthetic {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// Arm swing amplitude (deg, at arm_scale 1) and its lag behind the opposite leg: the arms swing
// about +-15 deg at 1.3 m/s, slightly after the legs (Meyns et al. 2013 report 10-20 deg).
constexpr double kArmSwingDeg = 15.0;
constexpr double kArmLagRad = 0.3;
// The arms hang: the canonical skeleton's arms point sideways (a T pose).
constexpr double kArmDropDeg = 80.0;

Eigen::Quaterniond zxy(double x_deg, double y_deg, double z_deg) {
  EulerAngles e;
  e.order = EulerOrder::kZXY;
  e.angles_rad = kRadPerDeg * Eigen::Vector3d(z_deg, x_deg, y_deg);
  return Eigen::Quaterniond(to_matrix(e));
}

Eigen::Quaterniond power(const Eigen::Quaterniond& q, double t) {
  return Eigen::Quaterniond::Identity().slerp(t, q);
}

}  // namespace

double Harmonics::operator()(double theta) const {
  double v = c0;
  for (int k = 0; k < 4; ++k)
    v += a[static_cast<std::size_t>(k)] * std::cos((k + 1) * theta) +
         b[static_cast<std::size_t>(k)] * std::sin((k + 1) * theta);
  return v;
}

const LegCurves& leg_curves() {
  // Least-squares fits (tools: numpy lstsq on 201 samples of the piecewise-linear template in
  // docs/locomotion_data.md); the fit error is below 5 deg everywhere.
  static const LegCurves curves{
      {7.50, {18.99, -2.36, -0.75, -0.04}, {-3.40, -5.74, 0.50, 0.11}},    // hip flexion -15..29
      {24.94, {-0.71, -15.30, -2.08, -1.84}, {-22.99, 4.43, 2.87, 0.98}},  // knee flexion 5..64
      {5.34, {1.59, -1.32, -4.34, 1.85}, {-0.60, -8.31, 1.77, 0.61}},      // ankle -10..19
      {4.63, {-7.00, 2.53, 0.37, -0.81}, {-4.41, 5.25, -3.11, 0.89}},      // toe extension -0..23
      {1.05, {0.33, 0.55, -0.13, -0.06}, {5.02, 0.28, 0.08, -0.09}},       // hip adduction -5..6
  };
  return curves;
}

std::vector<std::array<NoiseWave, 3>> draw_gait_noise(int joints,
                                                      double noise_deg,
                                                      std::uint64_t seed) {
  if (joints < 0 || !(noise_deg >= 0))
    throw std::invalid_argument("draw_gait_noise: expected joints >= 0 and noise_deg >= 0, got " +
                                std::to_string(joints) + " and " + std::to_string(noise_deg));
  std::mt19937_64 rng(seed);
  std::vector<std::array<NoiseWave, 3>> noise(static_cast<std::size_t>(joints));
  for (auto& joint : noise)
    for (NoiseWave& w : joint) {
      w.offset_deg = 0.5 * noise_deg * synthetic::detail::gaussian(rng);
      w.amplitude_deg = noise_deg * synthetic::detail::gaussian(rng);
      w.frequency_hz = synthetic::detail::uniform(rng, 0.05, 0.4);
      w.phase_rad = synthetic::detail::uniform(rng, 0, 2 * std::numbers::pi);
    }
  return noise;
}

std::vector<Eigen::Quaterniond> gait_rotations(const Skeleton& canonical,
                                               double phase_rad,
                                               double t_s,
                                               const GaitShape& shape) {
  const int n = canonical.size();
  std::vector<Eigen::Vector3d> xyz_deg(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  auto set = [&](const char* name, double x, double y, double z) {
    const auto j = canonical.find(name);
    if (!j)
      throw std::invalid_argument(std::string("gait_rotations: no joint '") + name +
                                  "' (hint: pass canonical_skeleton())");
    xyz_deg[static_cast<std::size_t>(*j)] = Eigen::Vector3d(x, y, z);
  };
  const LegCurves& c = leg_curves();
  const double phi = phase_rad;

  // Pelvis in the walking frame: anterior tilt 2 +- 1.5 deg twice per cycle, obliquity +-4 deg
  // (the swing side drops: the left side during right stance), rotation +-5 deg (the side of
  // the forward leg leads). Signs: Rx > 0 tilts +Y towards +Z (forward), Rz > 0 lifts the left
  // (+X) side, Ry > 0 brings the right (-X) side forward.
  const double tilt = 2 + 1.5 * std::cos(2 * phi);
  const double obliquity = -3 * std::sin(phi);
  const double rotation = 5 * shape.leg_scale * std::cos(phi);
  set("pelvis", tilt, rotation, obliquity);

  for (const double side : {-1.0, 1.0}) {  // right (-X), left (+X)
    const bool left = side > 0;
    const double theta = left ? phi + std::numbers::pi : phi;  // each leg's own phase
    // Hip: flexion brings the foot forward (+Z), which is a negative rotation about X; adduction
    // moves the foot towards the midline, Rz of -side.
    set(left ? "left_hip" : "right_hip",
        -shape.leg_scale * c.hip_flexion(theta),
        0,
        -side * c.hip_adduction(theta));
    set(left ? "left_knee" : "right_knee", c.knee_flexion(theta), 0, 0);
    // The ankle takes up the scaling of the hip, so the foot's pitch (the sum of the sagittal
    // angles) is the template's at every step length: the foot stays flat in stance and keeps
    // the template's toe clearance in swing.
    set(left ? "left_ankle" : "right_ankle",
        -c.ankle_dorsiflexion(theta) - (1 - shape.leg_scale) * c.hip_flexion(theta),
        0,
        0);
    set(left ? "left_toe" : "right_toe", -c.toe_extension(theta), 0, 0);
    // Arms swing opposite to the leg of their side: the right arm is forward at left heel strike.
    const double forward = side * shape.arm_scale * kArmSwingDeg * std::cos(phi - kArmLagRad);
    // Ry(b) swings the sideways arm forward by -side b before Rz lowers it; the elbow flexes more
    // when the arm is forward.
    set(left ? "left_shoulder" : "right_shoulder", 0, -side * forward, -side * kArmDropDeg);
    set(left ? "left_elbow" : "right_elbow", 0, -side * (18 + 0.5 * forward), 0);
  }
  // The thorax counter-rotates against the pelvis; the lower back undoes half the obliquity.
  set("lower_back", 0, -0.5 * rotation, -0.5 * obliquity);
  set("spine", 0, -0.4 * rotation, 0);
  set("chest", 0, -0.4 * rotation, 0);

  if (!shape.noise.empty()) {
    if (shape.noise.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument("gait_rotations: expected noise for " + std::to_string(n) +
                                  " joints, got " + std::to_string(shape.noise.size()));
    for (std::size_t j = 0; j < shape.noise.size(); ++j)
      for (int axis = 0; axis < 3; ++axis) {
        const NoiseWave& w = shape.noise[j][static_cast<std::size_t>(axis)];
        xyz_deg[j][axis] +=
            w.offset_deg +
            w.amplitude_deg * std::sin(2 * std::numbers::pi * w.frequency_hz * t_s + w.phase_rad);
      }
  }
  std::vector<Eigen::Quaterniond> q(static_cast<std::size_t>(n));
  for (std::size_t j = 0; j < q.size(); ++j)
    q[j] = zxy(xyz_deg[j].x(), xyz_deg[j].y(), xyz_deg[j].z());

  // Head stabilisation: the neck and head undo the rotation of the pelvis and spine relative to
  // the walking frame, 40 % in the lower neck, 30 % in the upper neck, the rest in the head, so
  // the head faces the walking direction (and the lower neck, which drives the arm models S4
  // and S5, moves with the gait).
  auto at = [&](const char* name) -> Eigen::Quaterniond& {
    return q[static_cast<std::size_t>(*canonical.find(name))];
  };
  const Eigen::Quaterniond thorax = at("pelvis") * at("lower_back") * at("spine") * at("chest");
  const Eigen::Quaterniond undo = thorax.conjugate();
  at("lower_neck") = at("lower_neck") * power(undo, 0.4);
  at("upper_neck") = at("upper_neck") * power(undo, 0.3);
  at("head") = at("head") * power(undo, 0.3);
  return q;
}

}  // namespace locoid::synthetic
