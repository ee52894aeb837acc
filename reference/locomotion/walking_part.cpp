#include "reference/locomotion/walking_part.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

namespace locoid {
namespace {

// Horizontal progress per second over the window around each frame (x, z; y is up).
std::vector<double> progress_m_s(const Eigen::Matrix3Xd& p, double frame_time_s) {
  const auto n = static_cast<int>(p.cols());
  const int half =
      std::max(1, static_cast<int>(std::lround(0.5 * kProgressWindowS / frame_time_s)));
  std::vector<double> v(static_cast<std::size_t>(n), 0.0);
  for (int t = 0; t < n; ++t) {
    const int a = std::max(0, t - half);
    const int b = std::min(n - 1, t + half);
    if (b == a) continue;
    const Eigen::Vector2d d(p(0, b) - p(0, a), p(2, b) - p(2, a));
    v[static_cast<std::size_t>(t)] = d.norm() / (static_cast<double>(b - a) * frame_time_s);
  }
  return v;
}

// walking_spans on the progress of each frame.
std::vector<FrameSpan> spans_of(const std::vector<double>& v, double frame_time_s) {
  std::vector<FrameSpan> runs;
  for (int t = 0; t < static_cast<int>(v.size()); ++t) {
    if (v[static_cast<std::size_t>(t)] < kMinWalkingSpeedMS) continue;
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

std::vector<FrameSpan> walking_spans(const Eigen::Matrix3Xd& pelvis_m, double frame_time_s) {
  return spans_of(progress_m_s(pelvis_m, frame_time_s), frame_time_s);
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
                                           double meters_per_unit,
                                           const std::string& who) {
  const double dt = c.capture.motion.frame_time_s;
  const Eigen::Matrix3Xd pelvis_m = c.pelvis_position * meters_per_unit;
  const std::vector<double> v = progress_m_s(pelvis_m, dt);
  const std::vector<FrameSpan> spans = spans_of(v, dt);
  if (spans.empty()) {
    char text[160];
    std::snprintf(text,
                  sizeof text,
                  ": expected a walk (the pelvis progressing at least %.1f m/s over a second), "
                  "got at most %.2f m/s",
                  kMinWalkingSpeedMS,
                  v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()));
    throw std::invalid_argument(who + text +
                                " (standing, stepping in place or a treadmill; hint: give "
                                "captures walking over the floor, a treadmill's with the belt's "
                                "travel added to the pelvis; docs/locomotion.md, \"The walking "
                                "part\")");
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
