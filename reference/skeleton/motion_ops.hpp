/// @file
/// Operations on whole motions: unit scaling, resampling to another frame time (slerp), a time
/// window, and rewriting every joint's rotation channels in another Euler order.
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

/// The frames of `motion` whose times t = frame * frame_time_s lie in [start_s, end_s] (an end
/// past the last frame is the last frame), e.g. the walking part of a capture that also
/// crouches. Throws std::invalid_argument (what was expected, what was given, the motion's
/// duration) unless 0 <= start_s < end_s, both finite, and the window holds at least 2 frames.
Motion time_window(const Motion& motion, double start_s, double end_s);

/// Rewrites every joint that has three rotation channels so that they come in `order`
/// (position channels first, then the rotations), converting the angles so that forward
/// kinematics is unchanged; along each joint's curve the Euler branch closest to the previous
/// frame is chosen. Throws std::invalid_argument for a proper Euler order (BVH cannot name the
/// same axis twice in a joint).
void set_rotation_order(Skeleton& skeleton, Motion& motion, EulerOrder order);

}  // namespace locoid
