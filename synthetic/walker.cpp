#include "synthetic/walker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "reference/rotation/euler.hpp"
#include "reference/skeleton/chains.hpp"
#include "synthetic/walker_gait.hpp"

namespace locoid::synthetic {
namespace {

constexpr double kToeOffPhase = 0.6 * 2 * std::numbers::pi;  // stance is 60 % of the cycle (Winter)
// The old stance foot hands the anchor to the new one at this phase of the old foot (54 %, 4 %
// into the new foot's stance): of 50, 52, 54, 55, 56, 57 and 60 % it gave the smallest GMD
// footskate ratio of the ground truth (0.26 % on a 5 m line and a 90 degree arc, noise 0).
constexpr double kAnchorSwitchPhase = 0.54 * 2 * std::numbers::pi;
// Pure pursuit: look this far ahead along the path, turn towards it with this time constant.
constexpr double kLookahead_m = 0.8;
constexpr double kSteerTimeConstant_s = 0.4;
// Into a turn the pelvis (and the trunk on it) turns ahead of the direction of travel and leans
// to the inside, the legs still stepping along the heading. Yaw lead = kTurnLeadTime_s x the
// turn rate omega; lean = kTurnLeanShare x atan(v omega / g), the share of the lean that balances
// the centripetal acceleration v omega. Why these values: they give the Bandai captures' turns
// (pelvis 4.8 and 9.8 degrees into the turn, lean 1.9 and 3.4 degrees, docs/locomotion_data.md)
// at the training paths' turns (0.3-1.1 rad/s): 0.15 s x 0.65 rad/s = 5.6 degrees, half of
// atan(1.3 x 0.65 / 9.81) = 2.5 degrees at 1.3 m/s on a 2 m radius.
constexpr double kTurnLeadTime_s = 0.15;
constexpr double kTurnLeanShare = 0.5;
constexpr double kGravity_m_s2 = 9.81;

// Sole points in the ankle and toe frames (canonical skeleton: the ankle is 0.09 m and the toe
// joint 0.02 m above the ground in the rest pose): heel, ball, toe tip.
const Eigen::Vector3d kHeelInAnkle(0, -0.09, -0.03);
const Eigen::Vector3d kBallInToe(0, -0.02, 0);
const Eigen::Vector3d kTipInToe(0, -0.02, 0.05);

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void require_range(double value, double lo, double hi, const char* field, const char* hint) {
  if (!(value >= lo && value <= hi))
    throw std::invalid_argument(std::string("walker: ") + field + ": expected a value in [" +
                                number(lo) + ", " + number(hi) + "], got " + number(value) +
                                " (hint: " + hint + ")");
}

double wrap_2pi(double a) {
  const double r = std::fmod(a, 2 * std::numbers::pi);
  return r < 0 ? r + 2 * std::numbers::pi : r;
}

struct Feet {
  int hip[2], ankle[2], toe[2];  // [0] right, [1] left
};

// The foot whose toe joint holds its ground position: from 4 % after its own heel strike to 4 %
// after the other foot's (in double support the older stance keeps the anchor while the new
// heel lands and the new foot comes flat).
int anchored_foot(double phase) {
  const double right = wrap_2pi(phase - (kAnchorSwitchPhase - std::numbers::pi));
  return right < std::numbers::pi ? 0 : 1;
}

bool in_stance(double leg_phase) { return wrap_2pi(leg_phase) < kToeOffPhase; }

// One frame of the canonical skeleton with the pelvis at (0, 0, 0): channel values (rotations
// continuous with `previous`), the toe joints relative to the pelvis, and the lowest sole point.
class PoseBuilder {
 public:
  PoseBuilder(const Skeleton& skeleton, GaitShape shape)
      : skeleton_(skeleton), shape_(std::move(shape)) {
    for (int k = 0; k < 2; ++k) {
      const std::string side = k == 0 ? "right_" : "left_";
      feet_.hip[k] = *skeleton.find(side + "hip");
      feet_.ankle[k] = *skeleton.find(side + "ankle");
      feet_.toe[k] = *skeleton.find(side + "toe");
    }
  }

  struct Result {
    Eigen::VectorXd frame;
    std::array<Eigen::Vector3d, 2> toe;  // relative to the pelvis, world axes
    double lowest_sole_y = 0;
  };

  /// turn_rate (rad/s) turns the pelvis ahead and leans it in (kTurnLeadTime_s, kTurnLeanShare);
  /// speed_m_s sets the lean.
  Result build(double phase,
               double t_s,
               double heading,
               double turn_rate,
               double speed_m_s,
               const Eigen::VectorXd* previous) const {
    std::vector<Eigen::Quaterniond> local = gait_rotations(skeleton_, phase, t_s, shape_);
    // The root as the gait makes it, and turned into the turn: the hips take the difference
    // back, so the legs keep their world orientation.
    const Eigen::Quaterniond stepping = facing_rotation(heading) * local[0];
    // Facing +Z, the side the heading turns to is the pelvis's +X: a rotation about +Z by -lean
    // tilts +Y towards it.
    const double lean = kTurnLeanShare * std::atan(speed_m_s * turn_rate / kGravity_m_s2);
    local[0] = facing_rotation(heading + kTurnLeadTime_s * turn_rate) *
               Eigen::AngleAxisd(-lean, Eigen::Vector3d::UnitZ()) * local[0];
    for (int hip : feet_.hip)
      local[static_cast<std::size_t>(hip)] =
          local[0].conjugate() * stepping * local[static_cast<std::size_t>(hip)];
    Result r;
    r.frame = Eigen::VectorXd::Zero(skeleton_.channel_count());
    for (int j = 0; j < skeleton_.size(); ++j) {
      const Eigen::Quaterniond q = local[static_cast<std::size_t>(j)];
      const int first = skeleton_.first_channel(j) + (j == 0 ? 3 : 0);
      const Eigen::Vector3d reference =
          previous ? Eigen::Vector3d(previous->segment<3>(first) * std::numbers::pi / 180)
                   : Eigen::Vector3d::Zero();
      const EulerAngles e = to_euler_closest(q.toRotationMatrix(), EulerOrder::kZXY, reference);
      r.frame.segment<3>(first) = e.angles_rad * 180 / std::numbers::pi;
    }
    const Pose pose = forward_kinematics(skeleton_, r.frame);
    r.lowest_sole_y = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 2; ++k) {
      const auto a = static_cast<std::size_t>(feet_.ankle[k]);
      const auto t = static_cast<std::size_t>(feet_.toe[k]);
      r.toe[static_cast<std::size_t>(k)] = pose.world_p[t];
      for (const Eigen::Vector3d& p :
           {Eigen::Vector3d(pose.world_p[a] + pose.world_q[a] * kHeelInAnkle),
            Eigen::Vector3d(pose.world_p[t] + pose.world_q[t] * kBallInToe),
            Eigen::Vector3d(pose.world_p[t] + pose.world_q[t] * kTipInToe)})
        r.lowest_sole_y = std::min(r.lowest_sole_y, p.y());
    }
    return r;
  }

  GaitShape& shape() { return shape_; }
  const Skeleton& skeleton() const { return skeleton_; }

 private:
  const Skeleton& skeleton_;
  GaitShape shape_;
  Feet feet_{};
};

// Two-link leg IK for the stance foot that is not the anchor (double support): bends the knee
// (about its own X axis) until the hip-ankle distance fits, swings the hip by the smallest
// rotation that puts the ankle on target, and gives the ankle the rotation that keeps the foot's
// world orientation, so the foot's toe joint lands on `toe_target` with the foot as the gait
// made it. `frame` holds the pelvis already placed.
void place_foot(const Skeleton& skeleton,
                int hip,
                Eigen::VectorXd& frame,
                const Eigen::Vector3d& toe_target) {
  const int knee = skeleton.children(hip).front();
  const int ankle = skeleton.children(knee).front();
  const int toe = skeleton.children(ankle).front();
  const Pose pose = forward_kinematics(skeleton, frame);
  const auto at = [](int j) { return static_cast<std::size_t>(j); };
  const Eigen::Quaterniond parent_q = pose.world_q[at(skeleton.joint(hip).parent)];
  const Eigen::Quaterniond ankle_q = pose.world_q[at(ankle)];
  const Eigen::Vector3d hip_p = pose.world_p[at(hip)];
  const Eigen::Vector3d ankle_target = toe_target - ankle_q * skeleton.joint(toe).offset;
  const Eigen::Vector3d thigh = skeleton.joint(knee).offset, shank = skeleton.joint(ankle).offset;
  const Eigen::Quaterniond knee_local(
      local_rotation(skeleton.joint(knee), frame.data() + skeleton.first_channel(knee)));
  // Knee: extra flexion (bisection; the hip-ankle distance shrinks as the knee bends). A target
  // out of reach leaves the knee straight and the toe short of it.
  const double d = (ankle_target - hip_p).norm();
  auto reach = [&](double delta) {
    return (thigh + knee_local * Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitX()) * shank).norm();
  };
  // Never past straight: the extra flexion is at least minus the knee's own flexion angle.
  double lo = -2 * std::atan2(knee_local.x(), knee_local.w()), hi = 1.5;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reach(mid) > d ? lo : hi) = mid;
  }
  const Eigen::Quaterniond knee_new =
      knee_local * Eigen::AngleAxisd(0.5 * (lo + hi), Eigen::Vector3d::UnitX());
  const Eigen::Quaterniond hip_q = pose.world_q[at(hip)];
  const Eigen::Vector3d ankle_now = hip_q * (thigh + knee_new * shank);
  const Eigen::Quaterniond hip_new =
      Eigen::Quaterniond::FromTwoVectors(ankle_now, ankle_target - hip_p) * hip_q;
  const Eigen::Quaterniond ankle_new = (hip_new * knee_new).conjugate() * ankle_q;
  const std::array<std::pair<int, Eigen::Quaterniond>, 3> joints = {
      {{hip, parent_q.conjugate() * hip_new}, {knee, knee_new}, {ankle, ankle_new}}};
  for (const auto& [joint, q] : joints) {
    const int first = skeleton.first_channel(joint);
    const Eigen::Vector3d reference = frame.segment<3>(first) * std::numbers::pi / 180;
    frame.segment<3>(first) =
        to_euler_closest(q.toRotationMatrix(), EulerOrder::kZXY, reference).angles_rad * 180 /
        std::numbers::pi;
  }
}

// Arc length of the path point nearest to `ground`, searched around the previous one (the walker
// moves forward along the path, so a window suffices and crossings of the path do not confuse it).
double track(const SampledPath& path, const Eigen::Vector2d& ground, double previous_s) {
  double best_s = previous_s, best_d = (path.at(previous_s).position - ground).squaredNorm();
  for (double s = previous_s - 0.2; s <= previous_s + 0.6; s += 0.01) {
    const double d = (path.at(s).position - ground).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = std::clamp(s, 0.0, path.length_m());
    }
  }
  return best_s;
}

struct Walk {
  std::vector<Eigen::VectorXd> frames;
  std::vector<double> phases;
  bool finished = false;  // reached the path's end within max_frames
};

// The walk itself: each frame the gait pose at the phase, the pelvis placed so the anchored toe
// keeps its ground position and the lowest sole point touches Y = 0, the other stance foot held
// by leg IK, then the heading steered (pure pursuit).
Walk walk_along(const Skeleton& skeleton,
                const PoseBuilder& builder,
                const SampledPath& path,
                const PathPose& start,
                double omega,
                double speed_m_s,
                double dt,
                int max_frames) {
  Walk walk;
  auto& frames = walk.frames;
  auto& phases = walk.phases;
  double heading = start.heading_rad, turn_rate = 0;
  double s_tracked = 0;
  int anchor_foot = -1;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 2> previous_toe;         // toe ground positions in the previous frame
  std::array<std::optional<Eigen::Vector2d>, 2> held;  // ground position a stance foot holds
  const std::array<int, 2> hips = {*skeleton.find("right_hip"), *skeleton.find("left_hip")};
  for (int f = 0; f < max_frames; ++f) {
    const double phase = omega * f * dt;
    const auto pose = builder.build(
        phase, f * dt, heading, turn_rate, speed_m_s, frames.empty() ? nullptr : &frames.back());
    const int foot = anchored_foot(phase);
    const auto k = static_cast<std::size_t>(foot);
    if (anchor_foot < 0)  // the first frame: the pelvis starts on the path's start
      anchor = start.position + path_from_world(pose.toe[k]);
    else if (foot != anchor_foot)  // the new anchor keeps where it was in the previous frame
      anchor = previous_toe[k];
    anchor_foot = foot;
    const Eigen::Vector2d pelvis = anchor - path_from_world(pose.toe[k]);
    Eigen::VectorXd frame = pose.frame;
    frame.head<3>() = world_from_path(pelvis, -pose.lowest_sole_y);
    std::array<Eigen::Vector2d, 2> toe;
    for (std::size_t i = 0; i < 2; ++i) toe[i] = pelvis + path_from_world(pose.toe[i]);
    if (f == 0) previous_toe = toe;
    // The other foot, while in stance (double support), holds the ground position it had when
    // it touched down (or when it handed over the anchor) by leg IK; its height is the gait's.
    const std::size_t other = 1 - k;
    const double other_phase = phase + (other == 0 ? 0.0 : std::numbers::pi);
    if (in_stance(other_phase)) {
      if (!held[other]) held[other] = previous_toe[other];
      const double height = -pose.lowest_sole_y + pose.toe[other].y();
      place_foot(skeleton, hips[other], frame, world_from_path(*held[other], height));
      toe[other] = *held[other];
    } else {
      held[other].reset();
    }
    held[k].reset();
    previous_toe = toe;
    frames.push_back(frame);
    phases.push_back(phase);

    s_tracked = track(path, pelvis, s_tracked);
    if (s_tracked >= path.length_m() - 1e-3 ||
        (path.at(path.length_m()).position - pelvis).norm() < 0.05) {
      walk.finished = true;
      break;
    }
    // Pure pursuit towards the point kLookahead_m ahead, as a first-order lag on the heading.
    // Beyond the end the target continues along the end tangent, so the last steps walk straight.
    const double ahead = s_tracked + kLookahead_m;
    const PathPose end = path.at(path.length_m());
    const Eigen::Vector2d target =
        ahead <= path.length_m()
            ? path.at(ahead).position
            : end.position + (ahead - path.length_m()) * Eigen::Vector2d(std::cos(end.heading_rad),
                                                                         std::sin(end.heading_rad));
    const Eigen::Vector2d to_target = target - pelvis;
    double desired = std::atan2(to_target.y(), to_target.x());
    desired += 2 * std::numbers::pi * std::round((heading - desired) / (2 * std::numbers::pi));
    heading += (desired - heading) * std::min(1.0, dt / kSteerTimeConstant_s);
    // The turn the pelvis leans into: the path's mean curvature over the look-ahead times the
    // speed (zero past the end). Not the steering's own heading rate: that follows the pelvis's
    // zig-zag and would sway the trunk at the stride frequency on a straight line.
    turn_rate = speed_m_s *
                std::remainder(path.at(std::min(ahead, path.length_m())).heading_rad -
                                   path.at(s_tracked).heading_rad,
                               2 * std::numbers::pi) /
                kLookahead_m;
  }

  return walk;
}

// The leg_scale whose stride (pelvis advance per gait cycle, walked on a straight line with the
// trial's cadence and frame time, no noise) is two steps, by bisection: the stride grows with
// the hip amplitude.
double calibrate_leg_scale(PoseBuilder builder, double step_length_m, double omega, double dt) {
  builder.shape().noise.clear();
  const SampledPath line(Path{{}, {LineSegment{100.0}}});
  const double cycle_frames = 2 * std::numbers::pi / (omega * dt);
  const int first = static_cast<int>(std::lround(cycle_frames));
  const int last = static_cast<int>(std::lround(3 * cycle_frames));
  auto stride_at = [&](double scale) {
    builder.shape().leg_scale = scale;
    const Walk walk = walk_along(builder.skeleton(), builder, line, {}, omega, 0.0, dt, last + 1);
    const double advance = walk.frames[static_cast<std::size_t>(last)][0] -
                           walk.frames[static_cast<std::size_t>(first)][0];
    return advance * cycle_frames / (last - first);
  };
  double lo = 0.5, hi = 1.6;
  if (stride_at(lo) > 2 * step_length_m || stride_at(hi) < 2 * step_length_m)
    throw std::invalid_argument("walker: step_length_m: expected a step the legs can make, got " +
                                number(step_length_m) + " m (hint: 0.4 .. 0.9 m)");
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stride_at(mid) < 2 * step_length_m ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

WalkTrial make_walk_trial(const WalkerParams& params) {
  require_range(params.speed_m_s, 0.3, 2.5, "speed_m_s", "metres per second");
  require_range(params.step_length_m, 0.4, 0.9, "step_length_m", "metres per step");
  require_range(params.frame_time_s, 1e-4, 0.1, "frame_time_s", "1 / fps, e.g. 1/60");
  require_range(params.noise_deg, 0, 10, "noise_deg", "degrees; 0 for none");
  const SampledPath path(params.path);
  require_range(path.length_m(), 1.0, 1e4, "path length", "a walk of at least 1 m");

  WalkTrial trial;
  trial.params = params;
  trial.skeleton = canonical_skeleton();
  const Skeleton& skeleton = trial.skeleton;
  GaitShape shape;
  shape.arm_scale = params.speed_m_s / 1.3;
  shape.noise = draw_gait_noise(skeleton.size(), params.noise_deg, params.seed);
  PoseBuilder builder(skeleton, shape);
  // One gait cycle is two steps: the phase advances 2 pi every 2 step_length / speed seconds.
  const double omega = 2 * std::numbers::pi * params.speed_m_s / (2 * params.step_length_m);
  const double dt = params.frame_time_s;
  builder.shape().leg_scale = calibrate_leg_scale(builder, params.step_length_m, omega, dt);
  const double walk_time_s = path.length_m() / params.speed_m_s;
  const int max_frames = static_cast<int>(std::ceil(2 * walk_time_s / dt)) + 2;

  const Walk walk = walk_along(
      skeleton, builder, path, params.path.start, omega, params.speed_m_s, dt, max_frames);
  if (!walk.finished)
    throw std::invalid_argument(
        "walker: path: expected a path the walker can follow, got one it did not finish in " +
        number(2 * walk_time_s) + " s (hint: arcs of radius >= 0.5 m and Beziers without cusps)");
  const auto& frames = walk.frames;
  const auto& phases = walk.phases;
  trial.motion.frame_time_s = dt;
  trial.motion.values.resize(static_cast<Eigen::Index>(frames.size()), skeleton.channel_count());
  trial.phase.resize(static_cast<Eigen::Index>(frames.size()));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    trial.motion.values.row(static_cast<Eigen::Index>(f)) = frames[f].transpose();
    trial.phase[static_cast<Eigen::Index>(f)] = phases[f];
    trial.contact[0].push_back(in_stance(phases[f]));
    trial.contact[1].push_back(in_stance(phases[f] + std::numbers::pi));
  }
  return trial;
}

}  // namespace locoid::synthetic
