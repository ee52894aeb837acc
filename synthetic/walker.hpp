/// @file
/// The procedural walker (docs/locomotion_data.md): locomotion-like trials on the canonical
/// 23-joint skeleton with the ground truth they were made from. The model
/// (docs/locomotion_data.md):
///  - a gait phase that advances at 2 pi speed / (2 step length) radians per second (one gait
///    cycle is two steps);
///  - every joint's rotation from four Fourier harmonics of the phase (walker_gait.hpp): hip
///    flexion about -15..+30 deg (scaled with the step length; -18..+37 at 0.7 m), knee 5..64
///    deg, ankle -10..+19 deg, arm swing +-15 deg opposite to the legs, pelvis tilt 0.5..3.5 deg,
///    obliquity +-3 deg and rotation +-5 deg, head stabilisation;
///  - a root that keeps the stance feet planted: while a foot is the anchor (from 4 % after its
///    heel strike to 4 % after the other's) its toe joint (the joint the footskate metric
///    scores) keeps its ground position exactly; the pelvis height puts the lowest sole point
///    of either foot on the ground (Y = 0), which gives the vertical bob; the hip adduction in
///    stance moves the pelvis over the stance foot, which gives the lateral zig-zag at step
///    frequency; in double support the other stance foot holds its ground position by two-link
///    leg IK (hip and knee; the ankle keeps the foot's orientation), so the ground truth has no
///    stance-foot sliding at all;
///  - a heading steered by pure pursuit towards the path point 0.8 m ahead of the pelvis's
///    nearest path point, so the root follows lines, arcs and Beziers; into a turn the pelvis
///    and trunk turn ahead (0.15 s x the turn rate) and lean in (half of atan(v omega / g)),
///    the legs stepping along the heading;
///  - the hip amplitude scaled (by bisection on a simulated straight walk) so that the pelvis
///    advances two step lengths per cycle, which makes the walking speed speed_m_s;
///  - smooth per-trial noise (offsets and slow waves of noise_deg) from the seed.
/// Walking starts at the path's start at a right heel strike and stops when the pelvis reaches
/// the path's end.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "reference/locomotion/path.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::synthetic {

struct WalkerParams {
  double speed_m_s = 1.3;            ///< in [0.3, 2.5]
  double step_length_m = 0.7;        ///< in [0.4, 0.9] (the amplitudes are scaled to give it)
  Path path;                         ///< at least 1 m long
  double frame_time_s = 1.0 / 60.0;  ///< in (0, 0.1]
  double noise_deg = 0.0;            ///< in [0, 10]
  std::uint64_t seed = 1;            ///< of the noise
};

struct WalkTrial {
  Skeleton skeleton;      ///< canonical_skeleton()
  Motion motion;          ///< BVH-ready channels, metres, degrees
  Eigen::VectorXd phase;  ///< gait phase per frame, radians, increasing (0 = right heel strike)
  std::array<std::vector<bool>, 2>
      contact;  ///< right, left foot in stance (heel strike to toe-off)
  WalkerParams params;
};

/// One trial. Throws std::invalid_argument (expected / got / hint) for parameters outside the
/// ranges above or an invalid path, and when the walk cannot follow the path (a turn too tight
/// to reach its end within twice the path's walking time).
WalkTrial make_walk_trial(const WalkerParams& params);

/// `trials` parameter sets drawn from `seed` (std::mt19937_64): speed uniform in [1.0, 1.6] m/s,
/// step length 0.7 m (speed / 1.3 m/s)^0.42 +- 0.04 m (0.59 .. 0.80 m), noise in [0.3, 1] deg, a
/// start anywhere in [-5, 5]^2 m with any heading, and a path of a 2-4 m line followed by 1 to 3
/// segments: lines of 2-5 m, arcs of radius 1.5-4 m turning 30-120 deg either way, or S-shaped
/// Beziers 3-5 m long. Throws std::invalid_argument unless trials >= 0.
std::vector<WalkerParams> random_walker_params(int trials, std::uint64_t seed);

}  // namespace locoid::synthetic
