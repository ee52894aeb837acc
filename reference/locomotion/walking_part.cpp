#include "reference/locomotion/walking_part.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace locoid {
namespace {

// Horizontal progress per second over the window around each frame (x, z; y is up), and whether
// it heads where the pelvis faces (within kMaxFacingOffDeg).
struct Progress {
  std::vector<double> speed;
  std::vector<bool> forward;
};

Progress progress_of(const Eigen::Matrix3Xd& p,
                     const Eigen::Matrix3Xd& facing,
                     double frame_time_s) {
  const auto n = static_cast<int>(p.cols());
  const int half =
      std::max(1, static_cast<int>(std::lround(0.5 * kProgressWindowS / frame_time_s)));
  const double min_cos = std::cos(kMaxFacingOffDeg * std::numbers::pi / 180);
  Progress v{std::vector<double>(static_cast<std::size_t>(n), 0.0),
             std::vector<bool>(static_cast<std::size_t>(n), false)};
  for (int t = 0; t < n; ++t) {
    const int a = std::max(0, t - half);
    const int b = std::min(n - 1, t + half);
    if (b == a) continue;
    const Eigen::Vector2d d(p(0, b) - p(0, a), p(2, b) - p(2, a));
    const Eigen::Vector2d f(facing(0, t), facing(2, t));
    v.speed[static_cast<std::size_t>(t)] = d.norm() / (static_cast<double>(b - a) * frame_time_s);
    v.forward[static_cast<std::size_t>(t)] = d.dot(f) >= min_cos * d.norm() * f.norm();
  }
  return v;
}

// walking_spans on the progress of each frame.
std::vector<FrameSpan> spans_of(const Progress& v, double frame_time_s) {
  std::vector<FrameSpan> runs;
  for (int t = 0; t < static_cast<int>(v.speed.size()); ++t) {
    const auto k = static_cast<std::size_t>(t);
    if (v.speed[k] < kMinWalkingSpeedMS || !v.forward[k]) continue;
    if (runs.empty() || runs.back().first + runs.back().count < t) runs.push_back({t, 0});
    ++runs.back().count;
  }
  const auto min_frames = static_cast<int>(std::ceil(kMinWalkingRunS / frame_time_s));
  std::vector<FrameSpan> long_runs;
  for (const FrameSpan& r : runs)
    if (r.count >= min_frames) long_runs.push_back(r);
  if (!long_runs.empty() || runs.empty()) return long_runs;
  return {*std::max_element(runs.begin(), runs.end(), [](const FrameSpan& a, const FrameSpan& b) {
    return a.count < b.count;
  })};
}

}  // namespace

std::vector<FrameSpan> walking_spans(const Eigen::Matrix3Xd& pelvis_m,
                                     const Eigen::Matrix3Xd& facing,
                                     double frame_time_s) {
  return spans_of(progress_of(pelvis_m, facing, frame_time_s), frame_time_s);
}

Eigen::Matrix3Xd pelvis_facing(const PreparedCapture& c, const ChainAssignment& chains) {
  const auto right = static_cast<std::size_t>(chains.chain(Chain::kRightLeg).front());
  const auto left = static_cast<std::size_t>(chains.chain(Chain::kLeftLeg).front());
  const int n = c.capture.motion.frames();
  Eigen::Matrix3Xd facing(3, n);
  for (int t = 0; t < n; ++t) {
    const Pose pose = forward_kinematics(c.capture.skeleton, c.capture.motion, t);
    // y up: left x up is the front of a body whose left is `left - right`.
    facing.col(t) = (pose.world_p[left] - pose.world_p[right]).cross(Eigen::Vector3d::UnitY());
  }
  return facing;
}

PreparedCapture crop(PreparedCapture c, FrameSpan span) {
  if (span.first == 0 && span.count == c.capture.motion.frames()) return c;
  c.capture.motion.values = c.capture.motion.values.middleRows(span.first, span.count).eval();
  c.pelvis_position = c.pelvis_position.middleCols(span.first, span.count).eval();
  c.pelvis_rotation = std::vector<Eigen::Quaterniond>(
      c.pelvis_rotation.begin() + span.first, c.pelvis_rotation.begin() + span.first + span.count);
  c.first_frame += span.first;
  return c;
}

std::vector<PreparedCapture> walking_parts(const PreparedCapture& c,
                                           const ChainAssignment& chains,
                                           double meters_per_unit,
                                           const std::string& who) {
  const double dt = c.capture.motion.frame_time_s;
  const Eigen::Matrix3Xd pelvis_m = c.pelvis_position * meters_per_unit;
  const Progress v = progress_of(pelvis_m, pelvis_facing(c, chains), dt);
  const std::vector<FrameSpan> spans = spans_of(v, dt);
  if (spans.empty()) {
    double fastest = 0, fastest_forward = 0;
    for (std::size_t t = 0; t < v.speed.size(); ++t) {
      fastest = std::max(fastest, v.speed[t]);
      if (v.forward[t]) fastest_forward = std::max(fastest_forward, v.speed[t]);
    }
    char text[256];
    if (fastest >= kMinWalkingSpeedMS)
      std::snprintf(text,
                    sizeof text,
                    ": expected a walk forwards (the pelvis progressing at least %.1f m/s over a "
                    "second within %.0f deg of where it faces), got at most %.2f m/s so; it "
                    "progresses at up to %.2f m/s facing away (walking backwards or sideways)",
                    kMinWalkingSpeedMS,
                    kMaxFacingOffDeg,
                    fastest_forward,
                    fastest);
    else
      std::snprintf(text,
                    sizeof text,
                    ": expected a walk (the pelvis progressing at least %.1f m/s over a second), "
                    "got at most %.2f m/s (standing, stepping in place or a treadmill)",
                    kMinWalkingSpeedMS,
                    fastest);
    throw std::invalid_argument(who + text +
                                " (hint: give captures walking forwards over the floor, a "
                                "treadmill's with the belt's travel added to the pelvis; "
                                "docs/locomotion.md, \"The walking part\")");
  }
  std::vector<PreparedCapture> parts;
  for (const FrameSpan& span : spans) parts.push_back(crop(c, span));
  return parts;
}

std::string part_seconds(const TrainingTrial& trial, double frame_time_s) {
  char text[64];
  std::snprintf(text,
                sizeof text,
                "%.2f-%.2f",
                trial.first_frame * frame_time_s,
                (trial.first_frame + static_cast<double>(trial.frames())) * frame_time_s);
  return text;
}

}  // namespace locoid
