#include "metrics/gait_metrics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "metrics/footskate.hpp"
#include "metrics/motion_scores.hpp"
#include "reference/locomotion/lowpass.hpp"

namespace locoid::metrics {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitY();

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

// Linear-interpolation quantile (numpy's default); NaN for an empty set.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return nan();
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

// Yaw of a horizontal direction about +Y, measured from +Z (positive turns towards +X, the
// left of a character facing +Z).
double yaw(const Eigen::Vector3d& v) { return std::atan2(v.x(), v.z()); }

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

// Horizontal speed (m/s) of a track by central differences (one-sided at the ends).
std::vector<double> horizontal_speed(const std::vector<Eigen::Vector3d>& p, double dt) {
  const std::size_t n = p.size();
  std::vector<double> v(n);
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t a = t == 0 ? 0 : t - 1, b = std::min(t + 1, n - 1);
    const Eigen::Vector3d d = p[b] - p[a];
    v[t] = std::hypot(d.x(), d.z()) / (dt * static_cast<double>(b - a));
  }
  return v;
}

struct Tracks {
  std::array<std::vector<Eigen::Vector3d>, 2> toe;  // right, left; metres
  std::array<std::vector<double>, 2> knee_deg;
  std::vector<Eigen::Vector3d> pelvis, head, facing;  // facing: the pelvis's forward, world
};

Tracks read_tracks(const Skeleton& skeleton,
                   const ChainAssignment& chains,
                   const Motion& motion,
                   double mpu) {
  const std::array<Chain, 2> legs = {Chain::kRightLeg, Chain::kLeftLeg};
  for (Chain leg : legs)
    if (chains.chain(leg).size() < 3)
      throw std::invalid_argument(
          "gait_metrics: expected at least 3 joints (hip, knee, ankle) in "
          "the " +
          std::string(to_string(leg)) + " chain, got " + std::to_string(chains.chain(leg).size()) +
          " (hint: use assign_chains on the skeleton)");
  const auto at = [](int j) { return static_cast<std::size_t>(j); };
  Tracks tr;
  for (int f = 0; f < motion.frames(); ++f) {
    const Pose pose = forward_kinematics(skeleton, motion, f);
    for (std::size_t k = 0; k < 2; ++k) {
      const std::vector<int>& leg = chains.chain(legs[k]);
      tr.toe[k].push_back(mpu * pose.world_p[at(foot_joint(chains, legs[k]))]);
      const Eigen::Quaterniond local =
          pose.world_q[at(leg[0])].inverse() * pose.world_q[at(leg[1])];
      tr.knee_deg[k].push_back(kDeg * 2 * std::atan2(local.vec().norm(), std::abs(local.w())));
    }
    tr.pelvis.push_back(mpu * pose.world_p[at(chains.pelvis)]);
    tr.head.push_back(mpu * pose.world_p[at(chains.chain(Chain::kSpine).back())]);
    // The pelvis faces left x up, left being the hip joints' line (not the rest pose's axes:
    // Bandai's joint frames are turned so that its rest pose lies on its side).
    tr.facing.push_back((pose.world_p[at(chains.chain(Chain::kLeftLeg).front())] -
                         pose.world_p[at(chains.chain(Chain::kRightLeg).front())])
                            .cross(kUp));
  }
  return tr;
}

FootGait foot_gait(const std::vector<Eigen::Vector3d>& toe,
                   const std::vector<double>& speed,
                   const GaitParams& p) {
  FootGait g;
  std::vector<double> still_heights, heights;
  std::size_t still = 0;
  for (std::size_t t = 0; t < toe.size(); ++t) {
    heights.push_back(toe[t].y());
    if (speed[t] < p.still_speed_m_s) {
      ++still;
      still_heights.push_back(toe[t].y());
    }
  }
  g.still_fraction = static_cast<double>(still) / static_cast<double>(toe.size());
  // A foot that is never still for 5 % of the frames has no stance height of its own: its low
  // heights stand in for it.
  g.floor_m = std::isfinite(p.floor_m)   ? p.floor_m
              : g.still_fraction >= 0.05 ? median(still_heights)
                                         : quantile(heights, 0.1);
  std::vector<double> stance_speed;
  double lowest = g.floor_m;
  for (std::size_t t = 0; t < toe.size(); ++t) {
    lowest = std::min(lowest, toe[t].y());
    if (toe[t].y() - g.floor_m < p.contact_height_m) stance_speed.push_back(speed[t]);
  }
  g.stance_fraction = static_cast<double>(stance_speed.size()) / static_cast<double>(toe.size());
  g.stance_speed_median_cm_s = 100 * median(stance_speed);
  g.penetration_cm = 100 * (g.floor_m - lowest);
  // Swings: runs of moving frames between two still ones (a run the clip cuts off is not one).
  std::vector<double> peaks;
  for (std::size_t t = 0; t < toe.size();) {
    if (speed[t] < p.still_speed_m_s) {
      ++t;
      continue;
    }
    double peak = toe[t].y();
    std::size_t end = t;
    for (; end < toe.size() && !(speed[end] < p.still_speed_m_s); ++end)
      peak = std::max(peak, toe[end].y());
    if (t > 0 && end < toe.size()) peaks.push_back(100 * (peak - g.floor_m));
    t = end;
  }
  g.swings = static_cast<int>(peaks.size());
  g.swing_clearance_cm = median(peaks);
  return g;
}

// Steps: the fore-aft separation d of the feet (left minus right, along the direction of
// travel) swings between + (left ahead: a left heel strike) and - once per step. A swing past
// +hysteresis (or -) between two swings the other way is one step, at its extremum, of length
// |d| there; the first and last swings are cut off by the clip and not counted, nor is a pose
// that never swings back (a frozen one).
void steps(const Tracks& tr,
           const std::vector<Eigen::Vector3d>& travel,
           double dt,
           const GaitParams& p,
           GaitMetrics& m) {
  const std::size_t n = travel.size();
  std::vector<double> d(n);
  for (std::size_t t = 0; t < n; ++t) d[t] = (tr.toe[1][t] - tr.toe[0][t]).dot(travel[t]);
  std::vector<std::size_t> at;
  int sign = 0, swings = 0;
  std::size_t best = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const int s = d[t] > p.step_hysteresis_m ? 1 : d[t] < -p.step_hysteresis_m ? -1 : 0;
    if (s != 0 && s != sign) {
      if (swings++ >= 2) at.push_back(best);  // the swing that just ended had one before it
      sign = s;
      best = t;
    } else if (sign != 0 && sign * d[t] > sign * d[best]) {
      best = t;
    }
  }
  m.steps = static_cast<int>(at.size());
  std::vector<double> lengths;
  for (std::size_t t : at) lengths.push_back(std::abs(d[t]));
  m.step_length_m = median(lengths);
  m.cadence_steps_min = at.size() < 2 ? nan()
                                      : 60.0 * static_cast<double>(at.size() - 1) /
                                            (dt * static_cast<double>(at.back() - at.front()));
  m.step_speed_m_s = m.step_length_m * m.cadence_steps_min / 60.0;
  m.step_speed_ratio = m.step_speed_m_s / m.speed_m_s;
}

void knee_ranges(const Tracks& tr, double dt, const GaitParams& p, GaitMetrics& m) {
  m.stride_s = std::isfinite(m.cadence_steps_min) && m.cadence_steps_min > 0
                   ? 120.0 / m.cadence_steps_min
                   : p.default_stride_s;
  const auto n = static_cast<std::size_t>(tr.knee_deg[0].size());
  const auto w = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(m.stride_s / dt)));
  std::vector<double> centre_s;
  for (std::size_t a = 0; a + w <= n; a += w) {
    double range = 0;
    for (const std::vector<double>& knee : tr.knee_deg) {
      const auto [lo, hi] = std::minmax_element(knee.begin() + static_cast<long>(a),
                                                knee.begin() + static_cast<long>(a + w));
      range += 0.5 * (*hi - *lo);
    }
    m.knee_range_per_stride_deg.push_back(range);
    centre_s.push_back(dt * (static_cast<double>(a) + 0.5 * static_cast<double>(w)));
  }
  m.knee_range_deg = median(m.knee_range_per_stride_deg);
  const double window = std::min(p.trend_window_s, 0.5 * m.duration_s);
  std::vector<double> first, last;
  for (std::size_t k = 0; k < centre_s.size(); ++k) {
    if (centre_s[k] <= window) first.push_back(m.knee_range_per_stride_deg[k]);
    if (centre_s[k] >= m.duration_s - window) last.push_back(m.knee_range_per_stride_deg[k]);
  }
  m.knee_range_first_deg = median(first);
  m.knee_range_last_deg = median(last);
  m.knee_trend = m.knee_range_last_deg / m.knee_range_first_deg;
}

EdgePose edge_pose(const Tracks& tr, const GaitMetrics& m, std::size_t from, std::size_t to) {
  EdgePose e;
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t t = from; t < to; ++t) {
      e.knee_max_deg = std::max(e.knee_max_deg, tr.knee_deg[k][t]);
      const double floor_m = k == 0 ? m.right.floor_m : m.left.floor_m;
      e.toe_height_max_cm = std::max(e.toe_height_max_cm, 100 * (tr.toe[k][t].y() - floor_m));
    }
  return e;
}

// In a turn (|travel yaw rate| above the threshold), the pelvis facing's yaw relative to the
// direction of travel and the sideways tilt of the pelvis-to-head line, both signed positive
// towards the inside (a left turn has a positive yaw rate about +Y).
void turns(const Tracks& tr,
           const std::vector<Eigen::Vector3d>& travel,
           double dt,
           const GaitParams& p,
           GaitMetrics& m) {
  const std::size_t n = travel.size();
  double into = 0, lean = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t a = t == 0 ? 0 : t - 1, b = std::min(t + 1, n - 1);
    const double rate = wrap(yaw(travel[b]) - yaw(travel[a])) / (dt * static_cast<double>(b - a));
    if (!(std::abs(rate) * kDeg > p.turn_rate_deg_s)) continue;
    const double inside = rate > 0 ? 1.0 : -1.0;
    ++m.turning_frames;
    into += inside * wrap(yaw(tr.facing[t]) - yaw(travel[t]));
    const Eigen::Vector3d left = kUp.cross(travel[t]);
    const Eigen::Vector3d trunk = tr.head[t] - tr.pelvis[t];
    lean += inside * std::atan2(trunk.dot(left), trunk.dot(kUp));
  }
  const double frames = static_cast<double>(m.turning_frames);
  m.pelvis_into_turn_deg = m.turning_frames == 0 ? nan() : kDeg * into / frames;
  m.trunk_lean_deg = m.turning_frames == 0 ? nan() : kDeg * lean / frames;
}

}  // namespace

GaitMetrics gait_metrics(const Skeleton& skeleton,
                         const ChainAssignment& chains,
                         const Motion& motion,
                         double meters_per_unit,
                         const GaitParams& params) {
  validate_motion(skeleton, motion, "gait_metrics", 3);
  if (!(std::isfinite(meters_per_unit) && meters_per_unit > 0))
    throw std::invalid_argument("gait_metrics: meters_per_unit: expected a positive number, got " +
                                std::to_string(meters_per_unit) + " (hint: estimate_units)");
  const double dt = motion.frame_time_s;
  const Tracks tr = read_tracks(skeleton, chains, motion, meters_per_unit);
  const std::size_t n = tr.pelvis.size();
  GaitMetrics m;
  m.duration_s = dt * static_cast<double>(n - 1);
  for (std::size_t k = 0; k < 2; ++k) {
    FootSeries& series = k == 0 ? m.right_series : m.left_series;
    series.speed_m_s = horizontal_speed(tr.toe[k], dt);
    const FootGait foot = foot_gait(tr.toe[k], series.speed_m_s, params);
    for (const Eigen::Vector3d& toe : tr.toe[k]) {
      series.toe_height_m.push_back(toe.y() - foot.floor_m);
      series.stance.push_back(series.toe_height_m.back() < params.contact_height_m);
    }
    series.knee_deg = tr.knee_deg[k];
    (k == 0 ? m.right : m.left) = foot;
  }

  for (std::size_t t = 0; t < n; ++t)
    m.no_support_frames += m.right_series.stance[t] || m.left_series.stance[t] ? 0 : 1;

  // The direction of travel: the tangent of the low-passed pelvis path.
  Eigen::MatrixXd pelvis(3, static_cast<Eigen::Index>(n));
  for (std::size_t t = 0; t < n; ++t) pelvis.col(static_cast<Eigen::Index>(t)) = tr.pelvis[t];
  const Eigen::MatrixXd smooth = zero_phase_lowpass(pelvis, params.path_cutoff_hz, dt);
  std::vector<Eigen::Vector3d> travel(n);
  double length = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const auto a = static_cast<Eigen::Index>(t == 0 ? 0 : t - 1);
    const auto b = static_cast<Eigen::Index>(std::min(t + 1, n - 1));
    Eigen::Vector3d v = smooth.col(b) - smooth.col(a);
    v.y() = 0;
    travel[t] = v.norm() > 0 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitZ();
    if (t > 0) {
      const auto i = static_cast<Eigen::Index>(t);
      const Eigen::Vector3d d = smooth.col(i) - smooth.col(i - 1);
      length += std::hypot(d.x(), d.z());
    }
  }
  m.speed_m_s = length / m.duration_s;
  steps(tr, travel, dt, params, m);
  knee_ranges(tr, dt, params, m);
  const auto edge = std::min(n, static_cast<std::size_t>(std::lround(params.edge_window_s / dt)));
  m.start = edge_pose(tr, m, 0, edge);
  m.end = edge_pose(tr, m, n - edge, n);
  turns(tr, travel, dt, params, m);
  return m;
}

double worse_stance_speed_cm_s(const GaitMetrics& g) {
  return std::max(g.right.stance_speed_median_cm_s, g.left.stance_speed_median_cm_s);
}

double worse_still_fraction(const GaitMetrics& g) {
  return std::min(g.right.still_fraction, g.left.still_fraction);
}

std::vector<std::pair<std::string, double>> gait_summary(const GaitMetrics& g) {
  return {
      {"stance_speed_median_cm_s", worse_stance_speed_cm_s(g)},
      {"still_fraction", worse_still_fraction(g)},
      {"penetration_cm", std::max(g.right.penetration_cm, g.left.penetration_cm)},
      {"cadence_steps_min", g.cadence_steps_min},
      {"step_length_m", g.step_length_m},
      {"step_speed_ratio", g.step_speed_ratio},
      {"knee_range_deg", g.knee_range_deg},
      {"knee_trend", g.knee_trend},
      {"start_knee_max_deg", g.start.knee_max_deg},
      {"start_toe_height_max_cm", g.start.toe_height_max_cm},
      {"end_knee_max_deg", g.end.knee_max_deg},
      {"end_toe_height_max_cm", g.end.toe_height_max_cm},
      {"pelvis_into_turn_deg", g.pelvis_into_turn_deg},
      {"trunk_lean_deg", g.trunk_lean_deg},
  };
}

}  // namespace locoid::metrics
