/// @file
/// Operations on whole motions: unit scaling, resampling to another frame time (slerp), and
/// rewriting every joint's rotation channels in another Euler order.
#pragma once

#include "reference/rotation/euler.hpp"
#include "reference/skeleton/skeleton.hpp"

namespace locoid {

/// Multiplies every position channel of `motion` by `factor` (pair with Skeleton::scale).
void scale_positions(const Skeleton& skeleton, Motion& motion, double factor);

/// The motion sampled every `frame_time_s` seconds from t = 0 to the last frame's time
/// (frames - 1) * motion.frame_time_s. Positions are interpolated linearly. A joint whose
/// rotation channels are three distinct axes is interpolated by slerp of its local rotation and
/// written back in its own order, the Euler branch closest to the linear interpolation of the
/// two neighbouring frames (so the Euler curves stay continuous); other rotation channels
/// (one or two axes) are interpolated linearly, which is exact for a single axis.
/// Throws std::invalid_argument unless frame_time_s is finite and > 0, and the motion has
/// skeleton.channel_count() columns. An empty motion stays empty; one frame stays one frame.
Motion resample(const Skeleton& skeleton, const Motion& motion, double frame_time_s);

/// Rewrites every joint that has three rotation channels so that they come in `order`
/// (position channels first, then the rotations), converting the angles so that forward
/// kinematics is unchanged; along each joint's curve the Euler branch closest to the previous
/// frame is chosen. Throws std::invalid_argument for a proper Euler order (BVH cannot name the
/// same axis twice in a joint).
void set_rotation_order(Skeleton& skeleton, Motion& motion, EulerOrder order);

}  // namespace locoid
