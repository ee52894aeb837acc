/// @file
/// Footskate of a motion (../shared/DESIGN.md section 6): the foot-skating ratio of GMD
/// (Karunratanakul et al. 2023, "Guided Motion Diffusion for controllable human motion
/// synthesis", their evaluation code's calculate_skating_ratio) and the mean horizontal foot
/// speed during contact. Definitions and their reasons: docs/locomotion_data.md.
#pragma once

#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::metrics {

/// The thresholds, as parameters (defaults: GMD's).
struct FootskateParams {
  double contact_height_m = 0.05;  ///< a foot below this height above the clip's floor touches it
  double skate_speed_m_s = 0.5;    ///< horizontal foot speed above this (and its average) skates
  int moving_average_frames = 5;   ///< the centred moving-average window, in frames
};

struct FootScore {
  double skate_ratio = 0;         ///< frame steps where this foot skates / all frame steps
  double contact_speed_cm_s = 0;  ///< mean horizontal speed over its contact steps (NaN if none)
  int contact_frames = 0;         ///< frame steps (f, f + 1) with the foot in contact in both
};

struct Footskate {
  FootScore left, right;
  double skate_ratio = 0;         ///< frame steps where either foot skates / all frame steps
  double contact_speed_cm_s = 0;  ///< over the contact steps of both feet (NaN if none)
};

/// "The foot" of a leg chain: its last joint, i.e. the toe (ball of the foot) of a 4-joint leg,
/// the joint GMD scores (SMPL's foot joints 10 and 11 sit at the ball of the foot). It is the
/// part of the foot that stays planted longest in stance (heel-off rolls about it).
int foot_joint(const ChainAssignment& chains, Chain leg);

/// Footskate of `motion` with world positions from forward kinematics (BVH convention, +Y up):
///  - floor: the lowest height (Y) that either foot joint reaches in the clip (the clip's own
///    floor, as the GMD-derived evaluation code that does not assume Y = 0 computes it), so a
///    capture whose ground is not at Y = 0 is scored fairly;
///  - step f (frames f and f + 1, f = 0 .. N-2): the foot is in contact if its height above the
///    floor is below contact_height_m in both frames; its horizontal (XZ) speed is the
///    displacement over the step divided by motion.frame_time_s (fps-aware), in m/s;
///  - the step skates if the foot is in contact and both its speed and the centred
///    moving average of the speed (window moving_average_frames, covering steps
///    f - w/2 .. f + (w-1)/2 as scipy's uniform_filter1d, averaged over the steps that exist at
///    the ends) exceed skate_speed_m_s.
/// Throws std::invalid_argument for fewer than 2 frames, a motion that does not fit the
/// skeleton, non-positive meters_per_unit or thresholds, or a leg chain without joints.
Footskate footskate(const Skeleton& skeleton,
                    const ChainAssignment& chains,
                    const Motion& motion,
                    double meters_per_unit,
                    const FootskateParams& params = {});

}  // namespace locoid::metrics
