/// @file
/// Motion scores of a synthesized (or any estimated) motion against the captured truth
/// (../shared/DESIGN.md section 6): the geodesic joint-angle error and the root-relative
/// mean joint position error. Footskate is in metrics/footskate.hpp. Definitions and their
/// reasons: docs/locomotion_data.md.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reference/skeleton/chains.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid::metrics {

/// Statistics of a set of angles, in degrees. p95 is the 95th percentile with linear
/// interpolation between order statistics (numpy's default).
struct AngleStats {
  double mean_deg = 0, rms_deg = 0, p95_deg = 0, max_deg = 0;
};

/// The statistics of `angles_deg` (all of them finite); all zero for an empty set.
AngleStats angle_stats(std::vector<double> angles_deg);

struct JointAngleError {
  AngleStats all;  ///< over every scored joint and frame
  /// The pelvis first (its rotation with the heading removed), then the chain joints in chain
  /// order; names are the skeleton's joint names.
  std::vector<std::pair<std::string, AngleStats>> per_joint;
  /// The five chains, names from to_string(Chain) ("right leg", ...); the pelvis is in none.
  std::vector<std::pair<std::string, AngleStats>> per_chain;
};

/// Geodesic joint-angle error, per frame and joint 2 atan2(|v|, |w|) of the relative quaternion
/// truth^-1 * estimate (locoid::geodesic_angle), in degrees:
///  - for every joint of the five chains, of its local rotation parent_R_joint;
///  - for the pelvis, of its world rotation with the heading (the twist about world +Y,
///    locoid::remove_heading) removed, so the score does not depend on which way either motion
///    walks (the heading comes from the path and is not the model's output).
/// Throws std::invalid_argument (expected / got / hint) unless both motions have
/// skeleton.channel_count() columns, the same number of frames (at least 1), and finite values.
JointAngleError joint_angle_error(const Skeleton& skeleton,
                                  const ChainAssignment& chains,
                                  const Motion& truth,
                                  const Motion& estimate);

/// Root-relative mean joint position error in millimetres: each frame's joint positions
/// (forward kinematics) of the chain joints are expressed in the pelvis's heading frame (pelvis
/// position subtracted, heading twist removed), and the Euclidean distance between truth and
/// estimate is averaged over chain joints and frames, times meters_per_unit * 1000. Same
/// checks as joint_angle_error; meters_per_unit must be positive and finite.
double mean_joint_position_error_mm(const Skeleton& skeleton,
                                    const ChainAssignment& chains,
                                    const Motion& truth,
                                    const Motion& estimate,
                                    double meters_per_unit);

/// Throws std::invalid_argument("<who>: ...") unless `motion` has skeleton.channel_count()
/// columns, at least `min_frames` frames, a positive finite frame time and finite values.
void validate_motion(const Skeleton& skeleton,
                     const Motion& motion,
                     const std::string& who,
                     int min_frames = 1);

}  // namespace locoid::metrics
