#include "reference/locomotion/path.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace locoid {
namespace {

// Lines and arcs are closed forms: only rounding of a few operations on O(10) m values.
constexpr double kExact = 1e-12;
// Bezier arc length by Gauss-Legendre on 256 intervals against a 200000-chord polyline, whose
// own error is ~L kappa^2 h^2 / 24 < 1e-10 m for these curves.
constexpr double kBezierLength = 1e-8;

double polyline_length(const BezierSegment& b) {
  const int n = 200000;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  double length = 0;
  for (int i = 1; i <= n; ++i) {
    const double t = double(i) / n, u = 1 - t;
    const Eigen::Vector2d p =
        3 * u * u * t * b.controls[0] + 3 * u * t * t * b.controls[1] + t * t * t * b.controls[2];
    length += (p - previous).norm();
    previous = p;
  }
  return length;
}

TEST(SampledPath, LineEndsWhereTheFormulaSays) {
  const Path path{{{1, 2}, std::numbers::pi / 6}, {LineSegment{5}}};
  const SampledPath sampled(path);
  EXPECT_NEAR(sampled.length_m(), 5, kExact);
  const PathPose end = sampled.at(5);
  EXPECT_NEAR(end.position.x(), 1 + 5 * std::cos(std::numbers::pi / 6), kExact);
  EXPECT_NEAR(end.position.y(), 2 + 5 * std::sin(std::numbers::pi / 6), kExact);
  EXPECT_NEAR(end.heading_rad, std::numbers::pi / 6, kExact);
}

TEST(SampledPath, ArcsEndWhereTheFormulaSays) {
  // Left 90 deg of radius 2 from the origin heading +x: centre (0, 2), end (2, 2), heading pi/2.
  const SampledPath left(Path{{}, {ArcSegment{2, std::numbers::pi / 2}}});
  EXPECT_NEAR(left.length_m(), std::numbers::pi, kExact);
  EXPECT_NEAR(left.at(std::numbers::pi).position.x(), 2, kExact);
  EXPECT_NEAR(left.at(std::numbers::pi).position.y(), 2, kExact);
  EXPECT_NEAR(left.at(std::numbers::pi).heading_rad, std::numbers::pi / 2, kExact);
  // Halfway: 45 degrees round the centre.
  EXPECT_NEAR(
      left.at(std::numbers::pi / 2).position.x(), 2 * std::sin(std::numbers::pi / 4), kExact);
  EXPECT_NEAR(
      left.at(std::numbers::pi / 2).position.y(), 2 - 2 * std::cos(std::numbers::pi / 4), kExact);
  const SampledPath right(Path{{}, {ArcSegment{3, -std::numbers::pi / 3}}});
  EXPECT_NEAR(right.at(right.length_m()).position.x(), 3 * std::sin(std::numbers::pi / 3), kExact);
  EXPECT_NEAR(
      right.at(right.length_m()).position.y(), -3 * (1 - std::cos(std::numbers::pi / 3)), kExact);
  EXPECT_NEAR(right.at(right.length_m()).heading_rad, -std::numbers::pi / 3, kExact);
}

TEST(SampledPath, HeadingIsUnwrappedAlongTheWholePath) {
  // A full circle after a quarter: the heading keeps growing (450 deg), no 2 pi jump; the circle
  // ends where it began.
  const SampledPath path(
      Path{{}, {ArcSegment{1, std::numbers::pi / 2}, ArcSegment{1.5, 2 * std::numbers::pi}}});
  const PathPose quarter = path.segment_start(1), end = path.at(path.length_m());
  EXPECT_NEAR(end.heading_rad, 2.5 * std::numbers::pi, kExact);
  EXPECT_NEAR((end.position - quarter.position).norm(), 0, kExact);
  EXPECT_NEAR(path.length_m(), std::numbers::pi / 2 + 3 * std::numbers::pi, kExact);
}

TEST(SampledPath, SegmentsChainAndClampOutsideTheirRange) {
  const SampledPath path(
      Path{{}, {LineSegment{5}, ArcSegment{2, std::numbers::pi / 2}, LineSegment{1}}});
  EXPECT_NEAR(path.length_m(), 6 + std::numbers::pi, kExact);
  EXPECT_NEAR(path.segment_start_m(2), 5 + std::numbers::pi, kExact);
  EXPECT_NEAR(path.at(path.length_m()).position.x(), 7, kExact);
  EXPECT_NEAR(path.at(path.length_m()).position.y(), 3, kExact);
  EXPECT_EQ(path.at(-1).position, path.at(0).position);
  EXPECT_EQ(path.at(100).position, path.at(path.length_m()).position);
}

TEST(SampledPath, BezierArcLengthMatchesAPolyline) {
  const BezierSegment s_curve{
      {Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 1), Eigen::Vector2d(3, 1)}};
  const SampledPath path(Path{{}, {s_curve}});
  EXPECT_NEAR(path.length_m(), polyline_length(s_curve), kBezierLength);
  // Evenly spaced collinear controls are a uniformly parameterised line.
  const SampledPath line(Path{
      {}, {BezierSegment{{Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(3, 0)}}}});
  EXPECT_NEAR(line.length_m(), 3, kBezierLength);
  EXPECT_NEAR(line.at(1.25).position.x(), 1.25, kBezierLength);
  // The end is P3 and its heading the end tangent P3 - P2 (here along +x).
  EXPECT_NEAR((path.at(path.length_m()).position - Eigen::Vector2d(3, 1)).norm(), 0, kBezierLength);
  EXPECT_NEAR(path.at(path.length_m()).heading_rad, 0, 1e-9);
}

TEST(SampledPath, BezierIsSampledByArcLength) {
  // Chords of 1 mm along the curve are 1 mm long (to the curvature's second order).
  const SampledPath path(Path{
      {}, {BezierSegment{{Eigen::Vector2d(2, 0), Eigen::Vector2d(2, 2), Eigen::Vector2d(0, 3)}}}});
  for (double s = 0; s + 1e-3 < path.length_m(); s += 0.37)
    EXPECT_NEAR((path.at(s + 1e-3).position - path.at(s).position).norm(), 1e-3, 1e-8) << s;
}

TEST(SampledPath, RejectsBadSegmentsNamingThem) {
  auto message = [](const Path& p) {
    try {
      SampledPath{p};
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{}, {LineSegment{1}, LineSegment{0}}}).find("segment 1: line length"),
            std::string::npos);
  EXPECT_NE(message({{}, {ArcSegment{-1, 1}}}).find("segment 0: arc radius"), std::string::npos);
  EXPECT_NE(message({{}, {ArcSegment{1, 0}}}).find("arc angle"), std::string::npos);
  EXPECT_NE(message({{}, {LineSegment{NAN}}}).find("expected a positive finite"),
            std::string::npos);
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  EXPECT_NE(message({{}, {BezierSegment{{zero, zero, zero}}}}).find("bezier length"),
            std::string::npos);
  Path bad_start{{{NAN, 0}, 0}, {LineSegment{1}}};
  EXPECT_NE(message(bad_start).find("start"), std::string::npos);
}

// Random smooth paths: lines, arcs and Beziers whose P1 lies on the incoming tangent.
Path random_smooth_path(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Path p{{{4 * u(rng) - 2, 4 * u(rng) - 2}, 2 * std::numbers::pi * u(rng)}, {}};
  const int segments = 1 + static_cast<int>(4 * u(rng));
  for (int k = 0; k < segments; ++k) {
    const double kind = u(rng);
    if (kind < 0.33)
      p.segments.push_back(LineSegment{0.2 + 3 * u(rng)});
    else if (kind < 0.66)
      p.segments.push_back(ArcSegment{0.5 + 3 * u(rng), (u(rng) - 0.5) * 4 * std::numbers::pi});
    else
      p.segments.push_back(BezierSegment{{Eigen::Vector2d(0.5 + u(rng), 0),
                                          Eigen::Vector2d(1 + 2 * u(rng), 2 * u(rng) - 1),
                                          Eigen::Vector2d(2 + 2 * u(rng), 2 * u(rng) - 1)}});
  }
  return p;
}

RC_GTEST_PROP(SampledPathProperty, PositionAndHeadingAreContinuous, ()) {
  const SampledPath path(random_smooth_path(*rc::gen::arbitrary<std::uint32_t>()));
  const double h = 1e-4;
  for (double s = 0; s + h <= path.length_m(); s += path.length_m() / 300) {
    const PathPose a = path.at(s), b = path.at(s + h);
    // Arc length: a chord of length h is at most h long, and not much shorter. The slack is
    // absolute: a Bezier's arc length comes from a Gauss-Legendre table inverted by Newton, and
    // segment ends are composed from those lengths, so positions carry errors of ~1e-9 m (seen:
    // 1.4e-9 m across a segment joint); 1e-8 m (10 nm) bounds that with margin.
    const double chord = (b.position - a.position).norm();
    constexpr double kSlack_m = 1e-8;
    RC_ASSERT(chord <= h + kSlack_m);
    RC_ASSERT(chord >= h * (1 - 1e-5) - kSlack_m);
    // The heading turns by at most h times the curvature (<= 2 per metre here and on Beziers
    // with these controls well below 1e3), never by 2 pi.
    RC_ASSERT(std::abs(b.heading_rad - a.heading_rad) < 0.1);
    // The heading is the direction of travel.
    const Eigen::Vector2d t = (b.position - a.position) / chord;
    const double mid = 0.5 * (a.heading_rad + b.heading_rad);
    RC_ASSERT((t - Eigen::Vector2d(std::cos(mid), std::sin(mid))).norm() < 1e-3);
  }
}

RC_GTEST_PROP(HeadingProperty, RemoveHeadingIgnoresAnyYaw, ()) {
  const double yaw = *rc::gen::inRange(-3140, 3140) * 1e-3;
  const Eigen::Vector3d axis(*rc::gen::inRange(-100, 100) * 1e-2 + 1e-3,
                             *rc::gen::inRange(-100, 100) * 1e-2,
                             *rc::gen::inRange(-100, 100) * 1e-2);
  const double tilt = *rc::gen::inRange(0, 1500) * 1e-3;  // below 86 deg: no upside-down
  const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt, axis.normalized()));
  const Eigen::Quaterniond yawed =
      Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())) * q;
  RC_ASSERT(remove_heading(q).angularDistance(remove_heading(yawed)) < 1e-12);
  // What is left has no rotation about +Y, and twist * swing gives q back.
  RC_ASSERT(std::abs(remove_heading(q).y()) < 1e-12);
  RC_ASSERT((heading_twist(q) * remove_heading(q)).angularDistance(q) < 1e-12);
}

TEST(PathCoordinates, FacingRotationWalksAlongTheHeading) {
  for (const double psi : {0.0, 0.3, std::numbers::pi / 2, -2.0}) {
    const Eigen::Vector3d forward = facing_rotation(psi) * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR((forward - world_from_path({std::cos(psi), std::sin(psi)})).norm(), 0, kExact);
    // The character's left (+X in its own frame) is the path's left.
    const Eigen::Vector3d left = facing_rotation(psi) * Eigen::Vector3d::UnitX();
    EXPECT_NEAR((left - world_from_path({-std::sin(psi), std::cos(psi)})).norm(), 0, kExact);
  }
  EXPECT_EQ(path_from_world(world_from_path({1.5, -2}, 3)), Eigen::Vector2d(1.5, -2));
}

}  // namespace
}  // namespace locoid
