#include "reference/locomotion/path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace locoid {
namespace {

constexpr int kBezierIntervals = 256;
// 5-point Gauss-Legendre nodes and weights on [-1, 1] (exact for polynomials of degree 9; the
// speed |B'(t)| of a cubic is the square root of a quartic, smooth wherever B' != 0).
constexpr std::array<double, 5> kGaussNodes = {
    -0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.2369268850561891,
                                                 0.4786286704993665,
                                                 0.5688888888888889,
                                                 0.4786286704993665,
                                                 0.2369268850561891};
// Below this length (metres) a Bezier is refused as having no direction to walk along.
constexpr double kMinBezierLength_m = 1e-9;

std::string number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

[[noreturn]] void fail(std::size_t k,
                       const std::string& field,
                       const std::string& expected,
                       double got,
                       const std::string& hint) {
  throw std::invalid_argument("path: segment " + std::to_string(k) + ": " + field + ": expected " +
                              expected + ", got " + number(got) + " (hint: " + hint + ")");
}

Eigen::Vector2d bezier_point(const BezierSegment& b, double t) {
  const double u = 1 - t;
  return 3 * u * u * t * b.controls[0] + 3 * u * t * t * b.controls[1] +
         t * t * t * b.controls[2];  // P0 = 0 in the segment frame
}

Eigen::Vector2d bezier_tangent(const BezierSegment& b, double t) {
  const double u = 1 - t;
  const Eigen::Vector2d& p1 = b.controls[0];
  const Eigen::Vector2d& p2 = b.controls[1];
  const Eigen::Vector2d& p3 = b.controls[2];
  return 3 * u * u * p1 + 6 * u * t * (p2 - p1) + 3 * t * t * (p3 - p2);
}

// Arc length of the Bezier between parameters t0 and t1.
double bezier_length(const BezierSegment& b, double t0, double t1) {
  const double half = 0.5 * (t1 - t0), mid = 0.5 * (t1 + t0);
  double sum = 0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i)
    sum += kGaussWeights[i] * bezier_tangent(b, mid + half * kGaussNodes[i]).norm();
  return half * sum;
}

// The branch of atan2(tangent) closest to `reference`. Where B' vanishes (a control point on
// P0 or P3) the tangent direction is its limit, taken just inside the curve.
double bezier_heading(const BezierSegment& b, double t, double reference) {
  Eigen::Vector2d d = bezier_tangent(b, t);
  if (d.norm() < 1e-12) d = bezier_tangent(b, std::clamp(t, 1e-6, 1 - 1e-6));
  const double a = std::atan2(d.y(), d.x());
  const double two_pi = 2 * std::numbers::pi;
  return a + two_pi * std::round((reference - a) / two_pi);
}

PathPose compose(const PathPose& frame, const PathPose& local) {
  const Eigen::Rotation2Dd R(frame.heading_rad);
  return {frame.position + R * local.position, frame.heading_rad + local.heading_rad};
}

double segment_length(const PathSegment& segment) {
  if (const auto* line = std::get_if<LineSegment>(&segment)) return line->length_m;
  if (const auto* arc = std::get_if<ArcSegment>(&segment))
    return arc->radius_m * std::abs(arc->angle_rad);
  return bezier_length(std::get<BezierSegment>(segment), 0, 1);
}

}  // namespace

void validate(const Path& path) {
  if (!path.start.position.allFinite() || !std::isfinite(path.start.heading_rad))
    throw std::invalid_argument(
        "path: start: expected a finite position and heading, got a NaN or Inf (hint: metres "
        "and degrees in the path file)");
  for (std::size_t k = 0; k < path.segments.size(); ++k) {
    const PathSegment& segment = path.segments[k];
    if (const auto* line = std::get_if<LineSegment>(&segment)) {
      if (!(std::isfinite(line->length_m) && line->length_m > 0))
        fail(k,
             "line length",
             "a positive finite number of metres",
             line->length_m,
             "a line walks straight ahead; drop it instead of giving it length 0");
    } else if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
      if (!(std::isfinite(arc->radius_m) && arc->radius_m > 0))
        fail(k,
             "arc radius",
             "a positive finite number of metres",
             arc->radius_m,
             "the sign of the angle says left (> 0) or right (< 0), the radius is always > 0");
      if (!(std::isfinite(arc->angle_rad) && arc->angle_rad != 0))
        fail(k,
             "arc angle",
             "a non-zero finite angle",
             arc->angle_rad,
             "> 0 turns left, < 0 turns right");
    } else {
      const auto& bezier = std::get<BezierSegment>(segment);
      for (std::size_t i = 0; i < 3; ++i)
        if (!bezier.controls[i].allFinite())
          fail(k,
               "bezier control " + std::to_string(i + 1),
               "finite coordinates",
               NAN,
               "P1, P2, P3 in metres, in the segment's start frame");
      const double length = bezier_length(bezier, 0, 1);
      if (!(length > kMinBezierLength_m))
        fail(k,
             "bezier length",
             "a curve longer than 1e-9 m",
             length,
             "P1, P2, P3 are relative to the segment's start, so all-zero controls are no curve");
    }
  }
}

SampledPath::SampledPath(const Path& path) : segments_(path.segments) {
  validate(path);
  starts_.push_back(path.start);
  cumulative_m_.push_back(0);
  bezier_.resize(segments_.size());
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    if (const auto* bezier = std::get_if<BezierSegment>(&segments_[k])) {
      BezierTable& table = bezier_[k];
      table.s_m.assign(1, 0.0);
      table.heading.assign(1, bezier_heading(*bezier, 0, 0));
      for (int i = 1; i <= kBezierIntervals; ++i) {
        const double t0 = (i - 1.0) / kBezierIntervals, t1 = double(i) / kBezierIntervals;
        table.s_m.push_back(table.s_m.back() + bezier_length(*bezier, t0, t1));
        table.heading.push_back(bezier_heading(*bezier, t1, table.heading.back()));
      }
    }
    const double length =
        bezier_[k].s_m.empty() ? segment_length(segments_[k]) : bezier_[k].s_m.back();
    cumulative_m_.push_back(cumulative_m_.back() + length);
    starts_.push_back(compose(starts_.back(), local_pose(k, length)));
  }
}

PathPose SampledPath::local_pose(std::size_t k, double s) const {
  const PathSegment& segment = segments_[k];
  if (std::holds_alternative<LineSegment>(segment)) return {Eigen::Vector2d(s, 0), 0};
  if (const auto* arc = std::get_if<ArcSegment>(&segment)) {
    // Centre at (0, side r); after arc length s the turned angle is phi = s / r.
    const double side = arc->angle_rad > 0 ? 1.0 : -1.0;
    const double phi = s / arc->radius_m;
    return {
        Eigen::Vector2d(arc->radius_m * std::sin(phi), side * arc->radius_m * (1 - std::cos(phi))),
        side * phi};
  }
  const auto& bezier = std::get<BezierSegment>(segment);
  const BezierTable& table = bezier_[k];
  // Interval i with s_m[i] <= s <= s_m[i + 1], then Newton on S(t) - s = 0 inside it (S' = |B'|).
  const auto upper = std::upper_bound(table.s_m.begin(), table.s_m.end(), s);
  const std::size_t i = std::min<std::size_t>(
      std::max<std::ptrdiff_t>(upper - table.s_m.begin() - 1, 0), kBezierIntervals - 1);
  const double t_lo = double(i) / kBezierIntervals, t_hi = (i + 1.0) / kBezierIntervals;
  const double ds = table.s_m[i + 1] - table.s_m[i];
  double t = ds > 0 ? t_lo + (t_hi - t_lo) * (s - table.s_m[i]) / ds : t_lo;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double f = table.s_m[i] + bezier_length(bezier, t_lo, t) - s;
    const double speed = bezier_tangent(bezier, t).norm();
    if (speed < 1e-12 || std::abs(f) < 1e-13) break;
    t = std::clamp(t - f / speed, t_lo, t_hi);
  }
  return {bezier_point(bezier, t), bezier_heading(bezier, t, table.heading[i])};
}

PathPose SampledPath::at(double arc_length_m) const {
  if (segments_.empty()) return starts_.front();
  const double s = std::clamp(arc_length_m, 0.0, length_m());
  const auto upper = std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), s);
  const std::size_t k = std::min<std::size_t>(
      std::max<std::ptrdiff_t>(upper - cumulative_m_.begin() - 1, 0), segments_.size() - 1);
  return compose(starts_[k], local_pose(k, s - cumulative_m_[k]));
}

Eigen::Vector3d world_from_path(const Eigen::Vector2d& ground, double height_m) {
  return {ground.x(), height_m, -ground.y()};
}

Eigen::Vector2d path_from_world(const Eigen::Vector3d& world) { return {world.x(), -world.z()}; }

Eigen::Quaterniond facing_rotation(double heading_rad) {
  // Ry(psi + pi/2) takes +Z to (cos psi, 0, -sin psi), the world direction of path heading psi.
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(heading_rad + std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
}

Eigen::Quaterniond heading_twist(const Eigen::Quaterniond& world_q) {
  // Swing-twist: the twist keeps w and the +Y part of the vector. For q = twist * swing (twist
  // on the left, in the world frame) the same projection holds, since q^-1 = swing^-1 twist^-1.
  const Eigen::Quaterniond q = world_q.normalized();
  const double norm = std::hypot(q.w(), q.y());
  if (norm < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(q.w() / norm, 0, q.y() / norm, 0);
}

Eigen::Quaterniond remove_heading(const Eigen::Quaterniond& world_q) {
  return heading_twist(world_q).conjugate() * world_q.normalized();
}

}  // namespace locoid
