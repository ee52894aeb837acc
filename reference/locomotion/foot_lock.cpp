#include "reference/locomotion/foot_lock.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/leg_kinematics.hpp"
#include "reference/rotation/rotation.hpp"
#include "reference/rotation/series.hpp"

namespace locoid {
namespace {

std::size_t at(int j) { return static_cast<std::size_t>(j); }
std::size_t at(Eigen::Index j) { return static_cast<std::size_t>(j); }

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Runs of `true` longer than min_frames, after gaps shorter than max_gap frames were filled.
std::vector<std::pair<Eigen::Index, Eigen::Index>> contact_runs(std::vector<bool> c,
                                                                Eigen::Index min_frames,
                                                                Eigen::Index max_gap) {
  const auto n = static_cast<Eigen::Index>(c.size());
  for (Eigen::Index t = 0; t < n;) {
    if (c[at(t)]) {
      ++t;
      continue;
    }
    Eigen::Index e = t;
    while (e < n && !c[at(e)]) ++e;
    if (t > 0 && e < n && e - t < max_gap)
      for (Eigen::Index k = t; k < e; ++k) c[at(k)] = true;
    t = e;
  }
  std::vector<std::pair<Eigen::Index, Eigen::Index>> runs;
  for (Eigen::Index t = 0; t < n;) {
    if (!c[at(t)]) {
      ++t;
      continue;
    }
    Eigen::Index e = t;
    while (e < n && c[at(e)]) ++e;
    if (e - t >= min_frames) runs.emplace_back(t, e);  // [t, e)
    t = e;
  }
  return runs;
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// The floor is the height of a trial's lowest stance toes (training_floor_m): a low percentile
// of all its toe-joint heights, robust to a few frames of noise. At the 25th percentile (the
// middle of the stance heights) about half of a replayed capture's stance frames were below it,
// and lifting them cost 0.14 of the 0.52 degrees of joint-angle error the cleanup added
// (locomotion/bandai); at the 5th: 0.49 in all.
constexpr double kFloorPercentile = 0.05;

// How finely the lock yields where its full correction leaves the training range: 8 halvings,
// 1/256 of the correction (under a millimetre for the 10-20 cm a stance foot slides).
constexpr int kYieldBisections = 8;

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
  // rotates about the toe by what is left (FootLockOptions::toe_pivot).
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

// One toe joint's track over the walk (metres) and the contact rules' verdicts per frame.
struct FootTrack {
  std::vector<Eigen::Vector3d> toe;
  std::vector<double> speed;   // horizontal, central differences (m/s)
  std::vector<bool> contact;   // within contact height and slow (FootLockOptions)
  std::vector<bool> on_floor;  // within floor contact height, slower than the floor speed
};

FootTrack foot_track(const std::vector<LegPose>& poses,
                     double mpu,
                     double dt,
                     double floor_m,
                     double walking_speed,
                     const FootLockOptions& o) {
  const auto N = static_cast<Eigen::Index>(poses.size());
  FootTrack f{std::vector<Eigen::Vector3d>(at(N)),
              std::vector<double>(at(N)),
              std::vector<bool>(at(N)),
              std::vector<bool>(at(N))};
  for (Eigen::Index t = 0; t < N; ++t) f.toe[at(t)] = mpu * poses[at(t)].foot;
  for (Eigen::Index t = 0; t < N; ++t) {
    const std::size_t a = at(std::max<Eigen::Index>(t - 1, 0));
    const std::size_t b = at(std::min<Eigen::Index>(t + 1, N - 1));
    const Eigen::Vector3d d = f.toe[b] - f.toe[a];
    const double v = std::hypot(d.x(), d.z()) / (dt * static_cast<double>(b - a));
    const double h = f.toe[at(t)].y() - floor_m;
    f.speed[at(t)] = v;
    f.contact[at(t)] = h < o.contact_height_m && v < o.contact_speed_fraction * walking_speed;
    f.on_floor[at(t)] =
        h < o.floor_contact_height_m && v < o.floor_contact_speed_fraction * walking_speed;
  }
  return f;
}

// Walking has no flight phase (FootLockOptions::support_swing_speed_fraction): where neither
// foot is in contact while one swings, the slower one within contact height supports.
void add_support_contacts(std::array<FootTrack, 2>& feet,
                          double floor_m,
                          double walking_speed,
                          const FootLockOptions& o) {
  for (std::size_t i = 0; i < feet[0].toe.size(); ++i) {
    if (feet[0].contact[i] || feet[1].contact[i]) continue;
    const std::size_t slow = feet[0].speed[i] <= feet[1].speed[i] ? 0 : 1;
    if (feet[slow].toe[i].y() - floor_m < o.contact_height_m &&
        feet[1 - slow].speed[i] > o.support_swing_speed_fraction * walking_speed)
      feet[slow].contact[i] = true;
  }
}

}  // namespace

double training_floor_m(const LocomotionModel& model) {
  std::vector<double> floors;
  const std::array<int, 2> feet = {model.chains.chain(Chain::kRightLeg).back(),
                                   model.chains.chain(Chain::kLeftLeg).back()};
  for (const TrainingTrial& trial : model.trials) {
    Eigen::Matrix3Xd pelvis = Eigen::Matrix3Xd::Zero(3, trial.frames());
    pelvis.row(1) = trial.zigzag_local.row(1).array() + model.pelvis_height_m;
    const Motion m = compose_motion(model.skeleton,
                                    model.chains,
                                    model.template_frame,
                                    model.meters_per_unit,
                                    model.frame_time_s,
                                    pelvis,
                                    Eigen::VectorXd::Zero(trial.frames()),
                                    trial.pelvis_rotation,
                                    trial.chains);
    std::vector<double> h;
    for (int f = 0; f < m.frames(); ++f) {
      const Pose pose = forward_kinematics(model.skeleton, m, f);
      for (int foot : feet) h.push_back(model.meters_per_unit * pose.world_p[at(foot)].y());
    }
    floors.push_back(percentile(h, kFloorPercentile));
  }
  return floors.empty() ? 0.0 : percentile(floors, 0.5);
}

Walk foot_lock(const LocomotionModel& model, const Walk& walk, const FootLockOptions& o) {
  return foot_lock(model, walk, training_floor_m(model), o);
}

Walk foot_lock(const LocomotionModel& model,
               const Walk& walk,
               double floor_m,
               const FootLockOptions& o) {
  const Skeleton& sk = model.skeleton;
  const double mpu = model.meters_per_unit, dt = model.frame_time_s;
  const Eigen::Index N = walk.pelvis_position.cols();
  if (N < 3) return walk;
  const double speed = std::max(mean_horizontal_speed(walk.pelvis_position, dt), 0.1);
  const std::array<Chain, 2> legs = {Chain::kRightLeg, Chain::kLeftLeg};
  const std::pair<int, int> hip_line = {model.chains.chain(Chain::kRightLeg).front(),
                                        model.chains.chain(Chain::kLeftLeg).front()};
  std::array<LegJoints, 2> joints{};
  std::array<bool, 2> solved_leg{};  // a leg of fewer than 3 joints is left as it is
  std::array<std::vector<LegPose>, 2> poses;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::vector<int>& leg = model.chains.chain(legs[k]);
    solved_leg[k] = leg.size() >= 3;
    if (!solved_leg[k]) continue;
    joints[k] = {leg[0], leg[1], leg[2], leg.back(), sk.joint(leg[0]).parent};
    poses[k].reserve(static_cast<std::size_t>(N));
  }
  LegKinematics kinematics(model, walk);
  for (Eigen::Index t = 0; t < N; ++t) {
    kinematics.pose(t);
    for (std::size_t k = 0; k < 2; ++k)
      if (solved_leg[k]) poses[k].push_back(leg_pose(kinematics, joints[k], hip_line));
  }
  Walk out = walk;
  std::array<FootTrack, 2> feet;
  for (std::size_t k = 0; k < 2; ++k)
    if (solved_leg[k]) feet[k] = foot_track(poses[k], mpu, dt, floor_m, speed, o);
  if (solved_leg[0] && solved_leg[1]) add_support_contacts(feet, floor_m, speed, o);
  for (std::size_t k = 0; k < 2; ++k) {
    if (!solved_leg[k]) continue;
    // Contacts and their lock points.
    const std::vector<Eigen::Vector3d>& toe = feet[k].toe;
    const std::vector<bool>& contact = feet[k].contact;
    const std::vector<bool>& on_floor = feet[k].on_floor;
    const auto frames = [dt](double s) { return static_cast<Eigen::Index>(std::lround(s / dt)); };
    const auto core = contact_runs(contact, frames(o.min_contact_s), frames(o.max_gap_s));
    // Each contact lasts on while its toe stays on the floor (FootLockOptions), up to the next
    // one; its lock point is the mean over the core frames only.
    std::vector<std::pair<Eigen::Index, Eigen::Index>> runs = core;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const Eigen::Index limit = std::min(r + 1 < runs.size() ? runs[r + 1].first : N,
                                          runs[r].second + frames(o.max_floor_extension_s));
      while (runs[r].second < limit && on_floor[at(runs[r].second)]) ++runs[r].second;
    }
    // Target per frame: raw toe, blended towards the nearest run's lock point.
    std::vector<Eigen::Vector3d> target(toe);
    const double blend = std::max(1.0, static_cast<double>(frames(o.blend_s)));
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const auto [s, e] = runs[r];
      Eigen::Vector3d lock = Eigen::Vector3d::Zero();
      for (Eigen::Index t = core[r].first; t < core[r].second; ++t) lock += toe[at(t)];
      lock /= static_cast<double>(core[r].second - core[r].first);
      lock.y() = std::max(lock.y(), floor_m);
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
    // Swings between two contacts: lift the toe to the clearance (FootLockOptions).
    for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
      const Eigen::Index s = runs[r].second, e = runs[r + 1].first;
      double peak = -std::numeric_limits<double>::infinity();
      for (Eigen::Index t = s; t < e; ++t) peak = std::max(peak, toe[at(t)].y() - floor_m);
      const double lift = o.swing_clearance_m - peak;
      if (!(lift > 0) || e - s < 2) continue;
      for (Eigen::Index t = s; t < e; ++t) {
        const double phase =
            std::numbers::pi * static_cast<double>(t - s + 1) / static_cast<double>(e - s + 1);
        target[at(t)].y() += lift * std::sin(phase) * std::sin(phase);
      }
    }
    Eigen::MatrixXd& chain = out.chains[static_cast<std::size_t>(legs[k])];
    const TrainingRange range = chain_training_range(model, legs[k]);
    for (Eigen::Index t = 0; t < N; ++t) {
      Eigen::Vector3d goal = target[at(t)];
      goal.y() = std::max(goal.y(), floor_m);
      if ((goal - toe[at(t)]).norm() < 1e-6) continue;
      const Eigen::Matrix<double, 9, 1> raw_leg = chain.col(t).head<9>();
      const auto solve = [&](double share) {
        return solve_leg(
            poses[k][at(t)], toe[at(t)] + share * (goal - toe[at(t)]), mpu, o.toe_pivot, raw_leg);
      };
      Eigen::Matrix<double, 9, 1> solved = solve(1.0);
      if (range.lo.size() >= 9 && !within(solved, raw_leg, range)) {
        // The lock yields: the largest share of the correction (bisection) that keeps the leg
        // within the allowed range. Within the training range alone it yielded too often: the
        // Bandai model's 1.6 m/s line kept its stance toes at 27-34 cm/s against 0.
        double fits = 0, fails = 1;
        for (int i = 0; i < kYieldBisections; ++i) {
          const double mid = 0.5 * (fits + fails);
          (within(solve(mid), raw_leg, range) ? fits : fails) = mid;
        }
        solved = fits > 0 ? solve(fits) : raw_leg;
      }
      chain.col(t).head<9>() = solved;
    }
  }
  return out;
}

}  // namespace locoid
