#include "reference/locomotion/capture.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "reference/skeleton/motion_ops.hpp"

namespace locoid {

void check_same_layout(const Skeleton& first,
                       const std::string& first_name,
                       const Skeleton& s,
                       const std::string& who) {
  const std::string hint = "every capture must use one skeleton (" + first_name + "'s)";
  if (s.size() != first.size())
    throw std::invalid_argument(who + ": expected " + std::to_string(first.size()) +
                                " joints (as " + first_name + "), got " + std::to_string(s.size()) +
                                " (hint: " + hint + ")");
  for (int j = 0; j < s.size(); ++j) {
    const Joint& a = first.joint(j);
    const Joint& b = s.joint(j);
    if (a.name != b.name || a.parent != b.parent || a.channels != b.channels)
      throw std::invalid_argument(who + ": joint " + std::to_string(j) + ": expected '" + a.name +
                                  "' with the parent and channels of " + first_name + ", got '" +
                                  b.name + "'" +
                                  (a.name == b.name ? " with another parent or channel list" : "") +
                                  " (hint: " + hint + ")");
  }
}

Capture at_frame_time(const Capture& capture, double frame_time_s) {
  if (!(frame_time_s > 0) ||
      std::abs(capture.motion.frame_time_s - frame_time_s) <= kFrameTimeToleranceS)
    return capture;
  return {capture.name, capture.skeleton, resample(capture.skeleton, capture.motion, frame_time_s)};
}

PreparedCapture pose_pelvis(Capture capture, int pelvis) {
  PreparedCapture p;
  const int N = capture.motion.frames();
  p.pelvis = pelvis;
  p.capture_frames = N;
  p.pelvis_position.resize(3, N);
  p.pelvis_rotation.resize(static_cast<std::size_t>(N));
  for (int t = 0; t < N; ++t) {
    const Pose pose = forward_kinematics(capture.skeleton, capture.motion, t);
    p.pelvis_position.col(t) = pose.world_p[static_cast<std::size_t>(pelvis)];
    p.pelvis_rotation[static_cast<std::size_t>(t)] = pose.world_q[static_cast<std::size_t>(pelvis)];
  }
  p.capture = std::move(capture);
  return p;
}

PreparedCapture prepare_capture(const Capture& capture, double frame_time_s, int pelvis) {
  return pose_pelvis(at_frame_time(capture, frame_time_s), pelvis);
}

}  // namespace locoid
