#include "reference/locomotion/foot_lock.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "reference/locomotion/contacts.hpp"
#include "reference/locomotion/leg_kinematics.hpp"
#include "reference/locomotion/training_feet.hpp"
#include "reference/rotation/rotation.hpp"
#include "reference/rotation/series.hpp"

namespace locoid {
namespace {

std::size_t at(Eigen::Index j) { return static_cast<std::size_t>(j); }

// The joints of a leg the IK moves.
struct LegJoints {
  int hip, knee, ankle, foot, parent;
};

// One frame of one leg as the IK needs it (file units), kept instead of the whole Pose: the
// poses of a 1 km walk (22k frames, three heap vectors each) made the cleanup spend a third of
// its time in malloc, memset and page faults. Posed by LegKinematics, not by forward kinematics
// of the walk's BVH motion: the Euler round trip and the whole skeleton's poses were most of
// what was left.
struct LegPose {
  Eigen::Vector3d hip, knee, ankle, foot;
  Eigen::Quaterniond hip_q, knee_q, ankle_q, parent_q;
  Eigen::Vector3d left;  // right hip to left hip: a straight knee's axis
};

LegPose leg_pose(const LegKinematics& p, const LegJoints& j, const std::pair<int, int>& hips) {
  return {p.position(j.hip),
          p.position(j.knee),
          p.position(j.ankle),
          p.position(j.foot),
          p.rotation(j.hip),
          p.rotation(j.knee),
          p.rotation(j.ankle),
          p.rotation(j.parent),
          p.position(hips.second) - p.position(hips.first)};
}

// The leg's hip, knee and ankle exp-maps (file's local rotations) that put the toe joint at
// `goal` (metres; foot_lock.hpp gives the method), each the 2 pi-equivalent nearest the raw one.
Eigen::Matrix<double, 9, 1> solve_leg(const LegPose& p,
                                      const Eigen::Vector3d& goal,
                                      double mpu,
                                      double toe_pivot,
                                      const Eigen::Matrix<double, 9, 1>& raw) {
  // In file units from here on.
  const Eigen::Vector3d H = p.hip, K = p.knee, A = p.ankle;
  // The ankle target T: the raw ankle carried with the toe (the foot translated), moved
  // toe_pivot of the way back to the raw ankle, at the foot's length from the toe goal; the foot
  // rotates about the toe by what is left (FootLockTuning::toe_pivot).
  const Eigen::Vector3d toe_goal = goal / mpu;
  const Eigen::Vector3d carried = A + (toe_goal - p.foot);
  const Eigen::Vector3d T =
      toe_goal +
      (p.foot - A).norm() * ((1 - toe_pivot) * carried + toe_pivot * A - toe_goal).normalized();
  const Eigen::Vector3d thigh = K - H, shank = A - K;
  const double a = thigh.norm(), b = shank.norm();
  const double c = std::clamp((T - H).norm(), std::abs(a - b) + 1e-9 * a, (a + b) * (1 - 1e-9));
  // Flexion = the angle between the thigh's and the shank's directions.
  const double flex_now = std::atan2(thigh.cross(shank).norm(), thigh.dot(shank));
  const double flex_new =
      std::numbers::pi - std::acos(std::clamp((a * a + b * b - c * c) / (2 * a * b), -1.0, 1.0));
  Eigen::Vector3d axis = thigh.cross(shank);
  if (axis.norm() < 0.05 * a * b) {
    // Nearly straight: bend about the pelvis's left axis (the hips' line). The part of left
    // perpendicular to the thigh: the sign of thigh x shank for a knee bending backwards.
    axis = p.left - p.left.dot(thigh) / (a * a) * thigh;
  }
  const Eigen::Quaterniond bend(Eigen::AngleAxisd(flex_new - flex_now, axis.normalized()));
  const Eigen::Vector3d A_bent = K + bend * shank;
  const Eigen::Quaterniond swing = Eigen::Quaterniond::FromTwoVectors(A_bent - H, T - H);
  const Eigen::Quaterniond hip_w = swing * p.hip_q;
  const Eigen::Quaterniond knee_w = swing * bend * p.knee_q;
  const Eigen::Quaterniond ankle_w =
      Eigen::Quaterniond::FromTwoVectors(p.foot - A, toe_goal - T) * p.ankle_q;
  const Eigen::Quaterniond parent_w = p.parent_q;
  const std::array<Eigen::Quaterniond, 3> local = {
      parent_w.conjugate() * hip_w, hip_w.conjugate() * knee_w, knee_w.conjugate() * ankle_w};
  // The 2 pi-equivalent nearest the raw exp-map: the signal stays continuous (and in the
  // training's branch, which check_walk compares with).
  Eigen::Matrix<double, 9, 1> out;
  for (Eigen::Index r = 0; r < 3; ++r)
    out.segment<3>(3 * r) =
        unwrap_exp_map(log_map(local[at(r)].normalized()), Eigen::Vector3d(raw.segment<3>(3 * r)));
  return out;
}

// Whether each component of `solved` lies within the range check_walk allows (the training range
// and its margin), widened to the raw value where that is outside it: the cleanup may not turn a
// walk the model made into one check_walk refuses.
bool within(const Eigen::Matrix<double, 9, 1>& solved,
            const Eigen::Matrix<double, 9, 1>& raw,
            const TrainingRange& range) {
  for (Eigen::Index r = 0; r < 9; ++r)
    if (solved(r) < std::min(range.lo(r) - range.margin(r), raw(r)) ||
        solved(r) > std::max(range.hi(r) + range.margin(r), raw(r)))
      return false;
  return true;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// Per frame, how far the other foot's support lets a swing toe be lifted: smoothstep of the
// frames to the nearest one where the other foot is in none of its contacts, over `blend`
// frames. Walking has no flight phase: a toe lifted while the other foot is off the floor would
// make one. All ones without another foot.
std::vector<double> support_weight(const std::vector<ContactRun>* other,
                                   Eigen::Index N,
                                   double blend) {
  std::vector<double> w(at(N), 1.0);
  if (!other) return w;
  std::vector<bool> down(at(N), false);
  for (const ContactRun& run : *other)
    for (Eigen::Index t = run.begin; t < run.end; ++t) down[at(t)] = true;
  std::vector<double> d(at(N));
  double run = 2 * blend;  // as far as needed before the first frame
  for (Eigen::Index t = 0; t < N; ++t) d[at(t)] = run = down[at(t)] ? run + 1 : 0;
  run = 2 * blend;
  for (Eigen::Index t = N - 1; t >= 0; --t) {
    run = down[at(t)] ? run + 1 : 0;
    d[at(t)] = std::min(d[at(t)], run);
  }
  for (Eigen::Index t = 0; t < N; ++t) w[at(t)] = smoothstep(d[at(t)] / blend);
  return w;
}

// The toe's target per frame: the raw toe, blended towards each contact's lock point at the
// training's stance height (smoothstep over blend_s), and lifted between two contacts to the
// training's swing height at that phase (swing_lift of LocomotionModel::swing_height_m), the lift
// eased in and out over blend_s and held to the other foot's support (support_weight). The lift
// keeps a swing toe off the floor; how high it swings is the model's: no higher than the raw
// swing's peak (lifted to the captures' peak, the active set's knees bent to 1.24 times their
// range). But a raw swing that does not clear the contact height is a shuffle, lifted to the
// captures' whole swing; between one and two contact heights the cap eases from their peak to the
// raw one.
std::vector<Eigen::Vector3d> lock_targets(const std::vector<Eigen::Vector3d>& toe,
                                          const std::vector<ContactRun>& runs,
                                          const std::vector<ContactRun>* other_runs,
                                          double floor_m,
                                          double stance_height_m,
                                          const Eigen::VectorXd& swing_height_m,
                                          double dt,
                                          const FootLockTuning& o) {
  const auto N = static_cast<Eigen::Index>(toe.size());
  std::vector<Eigen::Vector3d> target(toe);
  const double blend = std::max(1.0, static_cast<double>(std::lround(o.blend_s / dt)));
  for (const ContactRun& run : runs) {
    const Eigen::Index s = run.begin, e = run.end;
    Eigen::Vector3d lock = Eigen::Vector3d::Zero();
    for (Eigen::Index t = run.core_begin; t < run.core_end; ++t) lock += toe[at(t)];
    lock /= static_cast<double>(run.core_end - run.core_begin);
    lock.y() = floor_m + stance_height_m;
    const Eigen::Index from = std::max<Eigen::Index>(0, s - static_cast<Eigen::Index>(blend));
    const Eigen::Index to = std::min<Eigen::Index>(N, e + static_cast<Eigen::Index>(blend));
    for (Eigen::Index t = from; t < to; ++t) {
      const double w = t < s    ? smoothstep(1 - static_cast<double>(s - t) / blend)
                       : t >= e ? smoothstep(1 - static_cast<double>(t - e + 1) / blend)
                                : 1.0;
      Eigen::Vector3d& g = target[at(t)];
      g = (1 - w) * g + w * lock;
    }
  }
  const std::vector<double> support = support_weight(other_runs, N, blend);
  const double captured_peak =
      swing_height_m.size() == 0 ? 0.0 : o.swing_lift * swing_height_m.maxCoeff();
  for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
    const Eigen::Index s = runs[r].end, e = runs[r + 1].begin;
    double peak = 0;
    for (Eigen::Index t = s; t < e; ++t) peak = std::max(peak, target[at(t)].y() - floor_m);
    const double shuffle = 1 - smoothstep((peak - o.contact_height_m) / o.contact_height_m);
    const double cap = std::max(peak, shuffle * captured_peak);
    for (Eigen::Index t = s; t < e; ++t) {
      const double phase = static_cast<double>(t - s + 1) / static_cast<double>(e - s + 1);
      const double edge = static_cast<double>(std::min(t - s + 1, e - t)) / blend;
      const double height = std::min(cap, o.swing_lift * swing_height_at(swing_height_m, phase));
      Eigen::Vector3d& g = target[at(t)];
      g.y() += smoothstep(edge) * support[at(t)] * std::max(0.0, floor_m + height - g.y());
    }
  }
  return target;
}

// Both legs posed at every frame (a leg of fewer than 3 joints is not solved).
struct PosedLegs {
  std::array<bool, 2> solved{};
  std::array<std::vector<LegPose>, 2> poses;
};

constexpr std::array<Chain, 2> kLegs = {Chain::kRightLeg, Chain::kLeftLeg};

PosedLegs pose_legs(const LocomotionModel& model, const Walk& walk) {
  const std::pair<int, int> hip_line = {model.chains.chain(Chain::kRightLeg).front(),
                                        model.chains.chain(Chain::kLeftLeg).front()};
  PosedLegs legs;
  std::array<LegJoints, 2> joints{};
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<int>& leg = model.chains.chain(kLegs[k]);
    legs.solved[k] = leg.size() >= 3;
    if (!legs.solved[k]) continue;
    joints[k] = {leg[0], leg[1], leg[2], leg.back(), model.skeleton.joint(leg[0]).parent};
    legs.poses[k].reserve(static_cast<std::size_t>(walk.frames()));
  }
  LegKinematics kinematics(model, walk);
  for (Eigen::Index t = 0; t < walk.frames(); ++t) {
    kinematics.pose(t);
    for (std::size_t k = 0; k < 2; ++k)
      if (legs.solved[k]) legs.poses[k].push_back(leg_pose(kinematics, joints[k], hip_line));
  }
  return legs;
}

// Every frame of one leg re-solved towards its target (not below the floor). Where the full
// correction leaves the range check_walk allows, the lock yields: the largest share of the
// correction (bisection) that keeps the leg within it. Within the training range alone it
// yielded too often: the Bandai model's 1.6 m/s line kept its stance toes at 27-34 cm/s against
// 0.
void solve_leg_frames(const std::vector<LegPose>& poses,
                      const std::vector<Eigen::Vector3d>& toe,
                      const std::vector<Eigen::Vector3d>& target,
                      double floor_m,
                      double mpu,
                      const FootLockTuning& o,
                      const TrainingRange& range,
                      Eigen::MatrixXd& chain) {
  const int bisections = static_cast<int>(o.yield_bisections);
  for (Eigen::Index t = 0; t < chain.cols(); ++t) {
    Eigen::Vector3d goal = target[at(t)];
    goal.y() = std::max(goal.y(), floor_m);
    if ((goal - toe[at(t)]).norm() < 1e-6) continue;
    const Eigen::Matrix<double, 9, 1> raw_leg = chain.col(t).head<9>();
    const auto solve = [&](double share) {
      return solve_leg(
          poses[at(t)], toe[at(t)] + share * (goal - toe[at(t)]), mpu, o.toe_pivot, raw_leg);
    };
    Eigen::Matrix<double, 9, 1> solved = solve(1.0);
    if (range.lo.size() >= 9 && !within(solved, raw_leg, range)) {
      double fits = 0, fails = 1;
      for (int i = 0; i < bisections; ++i) {
        const double mid = 0.5 * (fits + fails);
        (within(solve(mid), raw_leg, range) ? fits : fails) = mid;
      }
      solved = fits > 0 ? solve(fits) : raw_leg;
    }
    chain.col(t).head<9>() = solved;
  }
}

}  // namespace

Walk foot_lock(const LocomotionModel& model, const Walk& walk) {
  return foot_lock(model,
                   training_ranges(model),
                   walk,
                   mean_horizontal_speed(walk.pelvis_position, model.frame_time_s));
}

Walk foot_lock(const LocomotionModel& model,
               const TrainingRanges& ranges,
               const Walk& walk,
               double walking_speed_m_s) {
  const FootLockTuning& o = model.tuning.foot_lock;
  const double mpu = model.meters_per_unit, dt = model.frame_time_s, floor_m = model.floor_m;
  if (walk.frames() < 3) return walk;
  const double speed = std::max(walking_speed_m_s, 0.1);
  const PosedLegs legs = pose_legs(model, walk);
  std::array<FootTrack, 2> feet;
  for (std::size_t k = 0; k < 2; ++k) {
    if (!legs.solved[k]) continue;
    std::vector<Eigen::Vector3d> toe(legs.poses[k].size());
    for (std::size_t t = 0; t < toe.size(); ++t) toe[t] = mpu * legs.poses[k][t].foot;
    feet[k] = foot_track(std::move(toe), dt, floor_m, speed, o);
  }
  if (legs.solved[0] && legs.solved[1]) add_support_contacts(feet, floor_m, speed, o);
  std::array<std::vector<ContactRun>, 2> runs;
  for (std::size_t k = 0; k < 2; ++k)
    if (legs.solved[k]) runs[k] = contact_runs(feet[k], dt, o);
  Walk out = walk;
  for (std::size_t k = 0; k < 2; ++k) {
    if (!legs.solved[k]) continue;
    const std::vector<ContactRun>* other = legs.solved[1 - k] ? &runs[1 - k] : nullptr;
    const std::vector<Eigen::Vector3d> target = lock_targets(
        feet[k].toe, runs[k], other, floor_m, model.stance_height_m, model.swing_height_m, dt, o);
    solve_leg_frames(legs.poses[k],
                     feet[k].toe,
                     target,
                     floor_m,
                     mpu,
                     o,
                     ranges.chains[kLegs[k]],
                     out.chains[kLegs[k]]);
  }
  return out;
}

}  // namespace locoid
