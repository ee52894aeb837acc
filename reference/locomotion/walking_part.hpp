/// @file
/// The walking parts of a capture (docs/locomotion.md, "The walking part"): captures of the field
/// start and end in other motions (CMU's "start, walk, stop" clips stand in a T-pose, shift and
/// kick for 3 s before the first step) or turn round between walks, and a model learned from them
/// learns those too. A part is where the pelvis progresses over the floor at a walker's pace.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// The span over which progress is measured, s: a stride of human walking lasts 0.9-1.4 s
/// (cadence 85-130 steps/min), so over one second the pelvis's sway and bob average out and what
/// is left is its progress.
inline constexpr double kProgressWindowS = 1.0;
/// Slower progress than this is not walking, m/s: human walking runs from about 0.2 m/s (the
/// slowest pathological and elderly gaits; typical slow walks 0.4-0.6) to 2 m/s; standing and
/// shifting weight progress at about 0.1 m/s over a second (CMU 131_01's stylised stand:
/// 0.06-0.17 between its moves). No fraction of the walk's own pace: a start out of a stand and
/// a stop into one are part of walking, and the walks begin and end so (Bandai's normal walk 001
/// accelerates from 0.24 to 1.2 m/s over its first 1.5 s).
inline constexpr double kMinWalkingSpeedMS = 0.2;

/// A frame walks forward where its pelvis faces within this of the direction it progresses in,
/// degrees: in forward walking the pelvis's yaw swings 4-8 degrees about the travel and leads into
/// a turn by at most 20 (issue 25's captures: 4-19 on 1 m arcs), a side step is 90 off and walking
/// backwards 180 (CMU 131_01 backs 0.3 m away from its start, facing away, before it turns and
/// walks).
inline constexpr double kMaxFacingOffDeg = 60.0;

/// Frames [first, first + count) of a capture.
struct FrameSpan {
  int first = 0;
  int count = 0;
};

/// A walk shorter than this is a start or a stop, not a part to learn from, s: two strides (a
/// stride lasts 0.9-1.4 s).
inline constexpr double kMinWalkingRunS = 2.0;

/// The walking runs of a pelvis path (3 x N world positions in metres, every frame_time_s) whose
/// pelvis faces `facing` (3 x N world directions; their horizontal part counts): a frame walks
/// where the horizontal distance covered in the kProgressWindowS around it (shortened at the
/// ends) is at least kMinWalkingSpeedMS per second, in a direction within kMaxFacingOffDeg of the
/// pelvis's facing. Every run of at least kMinWalkingRunS,
/// in order; where none is that long, the longest run alone (learn's model-size check then says
/// how much is missing); none where no frame walks. The whole path where every frame walks.
std::vector<FrameSpan> walking_spans(const Eigen::Matrix3Xd& pelvis_m,
                                     const Eigen::Matrix3Xd& facing,
                                     double frame_time_s);

/// The horizontal direction the pelvis of a prepared capture faces at each frame: the line from
/// its right hip to its left (the legs' first joints, posed by forward kinematics) turned a
/// quarter towards the front, whatever axes the skeleton's joint frames use.
Eigen::Matrix3Xd pelvis_facing(const PreparedCapture& capture, const ChainAssignment& chains);

/// The frames `span` of a prepared capture (motion, pelvis positions and rotations).
PreparedCapture crop(PreparedCapture capture, FrameSpan span);

/// The walking parts of a prepared capture (its pelvis in file units, meters_per_unit to
/// metres; its hips from `chains`), walking_spans cropped: a capture that walks across the room,
/// turns round on the spot and walks back gives two. Throws std::invalid_argument ("<who>: ...",
/// with the capture's best progress and a hint) where no frame walks.
std::vector<PreparedCapture> walking_parts(const PreparedCapture& capture,
                                           const ChainAssignment& chains,
                                           double meters_per_unit,
                                           const std::string& who);

/// "3.50-6.77": the seconds of its capture a trial holds (TrainingTrial::first_frame), for
/// learn's messages.
std::string part_seconds(const TrainingTrial& trial, double frame_time_s);

}  // namespace locoid
