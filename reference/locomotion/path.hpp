/// @file
/// Walking paths on the ground (docs/locomotion_data.md; ../shared/DESIGN.md 2.6): a start pose and
/// a list of segments, each a straight line, a circular arc or a cubic Bezier curve, and their
/// arc-length sampling.
///
/// Coordinates: a 2-D ground point (a, b) is the world point (X = a, Z = -b) of the BVH world
/// (+Y up, the ground is the XZ plane), so that "heading along +x, a positive angle turns left"
/// holds for a character walking with +Y up (walking along +X its left is -Z). The heading psi is
/// the direction of travel (cos psi, sin psi) in path coordinates; a positive arc angle
/// increases psi. Lengths in metres, angles in radians.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <variant>
#include <vector>

namespace locoid {

/// A position on the ground and the direction of travel there.
struct PathPose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading_rad = 0;
};

/// Straight ahead for length_m (> 0).
struct LineSegment {
  double length_m;
};

/// A circular arc of radius_m (> 0) turning by angle_rad (non-zero; > 0 turns left; any
/// magnitude, so a full circle is 2 pi).
struct ArcSegment {
  double radius_m;
  double angle_rad;
};

/// A cubic Bezier curve P0 P1 P2 P3 with P0 the segment's start; P1, P2, P3 are given in the
/// segment's start frame (x forward along the incoming heading, y to the left). Its tangent at
/// P0 need not be the incoming heading (the path then has a corner there).
struct BezierSegment {
  std::array<Eigen::Vector2d, 3> controls;
};

using PathSegment = std::variant<LineSegment, ArcSegment, BezierSegment>;

/// Where the walk starts and the segments walked one after the other, each starting where the
/// previous one ends, in its end direction.
struct Path {
  PathPose start;
  std::vector<PathSegment> segments;
};

/// Throws std::invalid_argument (expected / got / hint) naming the segment ("segment 2: arc
/// radius ...") for a non-finite start, a non-positive or non-finite line length or arc radius,
/// a zero or non-finite arc angle, a non-finite Bezier control or a Bezier of zero length.
void validate(const Path& path);

/// A path sampled by arc length. Lines and arcs are evaluated in closed form; a Bezier's arc
/// length is integrated by 5-point Gauss-Legendre on 256 equal parameter intervals (error far
/// below 1e-9 m for the curves a person writes) and inverted by Newton's method on that table.
class SampledPath {
 public:
  /// Validates the path (see validate) and precomputes each segment's start pose and length.
  explicit SampledPath(const Path& path);

  /// Total length in metres (0 for a path without segments).
  double length_m() const { return cumulative_m_.back(); }
  /// The pose at arc length s, clamped to [0, length_m()]. The heading is the tangent direction,
  /// unwrapped along the path (continuous wherever the path is smooth; no 2 pi jumps), e.g. a
  /// 90 degree left arc followed by a 360 degree left arc ends at heading + 450 degrees.
  PathPose at(double arc_length_m) const;
  /// The start pose of segment k (k = segments().size() gives the end pose).
  const PathPose& segment_start(std::size_t k) const { return starts_.at(k); }
  /// Arc length at the start of segment k (k = segments().size() gives length_m()).
  double segment_start_m(std::size_t k) const { return cumulative_m_.at(k); }
  const std::vector<PathSegment>& segments() const { return segments_; }

 private:
  struct BezierTable {
    std::vector<double> s_m;      // arc length at parameter t_i = i / intervals
    std::vector<double> heading;  // unwrapped local tangent angle at t_i
  };
  PathPose local_pose(std::size_t k, double s) const;

  std::vector<PathSegment> segments_;
  std::vector<PathPose> starts_;      // segments_.size() + 1 poses
  std::vector<double> cumulative_m_;  // segments_.size() + 1 arc lengths
  std::vector<BezierTable> bezier_;   // one per segment (empty unless a Bezier)
};

/// The world point (X = a, Y = height, Z = -b) of a ground point (a, b).
Eigen::Vector3d world_from_path(const Eigen::Vector2d& ground, double height_m = 0);
/// The ground point (a, b) = (X, -Z) of a world point (its height dropped).
Eigen::Vector2d path_from_world(const Eigen::Vector3d& world);
/// The rotation about world +Y that turns a character built facing +Z (the canonical skeleton,
/// BVH convention) to walk along path heading psi: a yaw of psi + pi/2.
Eigen::Quaterniond facing_rotation(double heading_rad);

/// Swing-twist split of a world rotation about world +Y: q = twist * swing with twist a pure
/// rotation about +Y (the heading part) and swing free of any rotation about +Y. Undefined only
/// when q turns +Y upside down exactly (a 180 degree tilt), where the identity twist is returned.
Eigen::Quaterniond heading_twist(const Eigen::Quaterniond& world_q);
/// twist^-1 * q: the rotation with its heading removed (../shared/DESIGN.md 2.6 for the pelvis).
Eigen::Quaterniond remove_heading(const Eigen::Quaterniond& world_q);

}  // namespace locoid
