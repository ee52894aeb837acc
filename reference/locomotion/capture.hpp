/// @file
/// The first stage of the locomotion pipeline: a motion capture as learning and evaluation take
/// it, at the model's frame time, its layout checked, its pelvis posed once (forward kinematics
/// is the costly part of reading a capture's signals).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "reference/skeleton/skeleton.hpp"

namespace locoid {

/// One capture.
struct Capture {
  std::string name;  ///< for messages and the baselines (e.g. the file name)
  Skeleton skeleton;
  Motion motion;
};

/// The frame rate the locomotion models run at unless asked otherwise: 30 fps. Why one rate:
/// the block rows (s = 2n), the rho bound of the state memory and the warm-up stride are counted
/// in frames and were chosen at 30 fps (the Bandai walks' rate, the paper's); at 120 fps s = 20
/// spans 0.17 s of a 1.1 s gait cycle instead of 0.67 s, and the procedural 120 fps walks gave a
/// zig-zag model with rho 1.05 and stance feet sliding at 15 cm/s (docs/locomotion.md, "Frame
/// rate"). Captures at other rates are resampled to it; `walk --fps` resamples the output.
inline constexpr double kModelFrameTimeS = 1.0 / 30.0;
/// Frame times that differ by less than this are one rate (BVH files print 7 digits:
/// 0.0333333 for 30 fps).
inline constexpr double kFrameTimeToleranceS = 1e-6;

/// Throws std::invalid_argument ("<who>: ...", expected/got/hint) unless `got` has the joints
/// (names, parents, channels) of `expected`, the skeleton of `expected_name`.
void check_same_layout(const Skeleton& expected,
                       const std::string& expected_name,
                       const Skeleton& got,
                       const std::string& who);

/// The capture resampled to frame_time_s (0 or a rate within kFrameTimeToleranceS: as it is;
/// resampling a 30 fps file that says 0.0333333 by 3e-8 s per frame would change nothing but
/// the rounding, which learning amplifies).
Capture at_frame_time(const Capture& capture, double frame_time_s);

/// A capture with its pelvis posed: world position (file units) and rotation per frame.
struct PreparedCapture {
  Capture capture;
  int pelvis = -1;
  int first_frame = 0;     ///< of `capture` in the capture it was cut from (walking_part.hpp)
  int capture_frames = 0;  ///< of the capture it was cut from
  Eigen::Matrix3Xd pelvis_position;  ///< file units
  std::vector<Eigen::Quaterniond> pelvis_rotation;
};

/// The pelvis of `capture` (already at its frame time) posed by forward kinematics.
PreparedCapture pose_pelvis(Capture capture, int pelvis);

/// at_frame_time, then pose_pelvis.
PreparedCapture prepare_capture(const Capture& capture, double frame_time_s, int pelvis);

}  // namespace locoid
