#include "reference/locomotion/speed_law.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/contacts.hpp"
#include "reference/skeleton/motion_ops.hpp"

namespace locoid {

SpeedRange training_speed_range(const LocomotionModel& model) {
  if (model.trials.empty()) return {model.mean_speed_m_s, model.mean_speed_m_s};
  SpeedRange r{model.trials.front().speed_m_s, model.trials.front().speed_m_s};
  for (const TrainingTrial& t : model.trials) {
    r.min_m_s = std::min(r.min_m_s, t.speed_m_s);
    r.max_m_s = std::max(r.max_m_s, t.speed_m_s);
  }
  return r;
}

SpeedPlan plan_speed(const LocomotionModel& model, double speed_m_s) {
  if (!(std::isfinite(speed_m_s) && speed_m_s > 0))
    throw std::invalid_argument("walk: speed: expected a finite speed > 0 m/s, got " +
                                std::to_string(speed_m_s));
  const SpeedRange range = training_speed_range(model);
  const double cascade = std::clamp(speed_m_s, range.min_m_s, range.max_m_s);
  return {cascade, cascade / speed_m_s};
}

SpeedChoice choose_speed(const LocomotionModel& model,
                         double speed_m_s,
                         const std::function<bool(double)>& probe_walks) {
  const SpeedPlan plan = plan_speed(model, speed_m_s);
  const bool within = plan.time_scale == 1;
  const SpeedPlan asked{speed_m_s, 1};
  if (probe_walks(speed_m_s))
    return {asked, within ? SpeedWalked::kWithinTraining : SpeedWalked::kCascadeBeyond};
  if (!within) return {plan, SpeedWalked::kWarped};
  const double mean = model.mean_speed_m_s;
  if (mean != speed_m_s && mean > 0 && probe_walks(mean))
    return {{mean, mean / speed_m_s}, SpeedWalked::kWarpedWithin};
  return {asked, SpeedWalked::kWithinTraining};  // nothing that walks better: the cascade's own
}

std::string describe_speed(const LocomotionModel& model,
                           double speed_m_s,
                           const SpeedChoice& choice) {
  const SpeedWalked walked = choice.walked;
  const SpeedPlan& plan = choice.plan;
  if (walked == SpeedWalked::kWithinTraining) return "";
  const SpeedRange range = training_speed_range(model);
  const auto m_s = [](double v) {
    std::ostringstream out;
    out << std::setprecision(3) << v;
    return out.str();
  };
  const char* where = walked == SpeedWalked::kWarpedWithin ? "within"
                      : speed_m_s > range.max_m_s          ? "beyond"
                                                           : "below";
  std::string line = m_s(speed_m_s) + " m/s is " + where + " the training speeds " +
                     m_s(range.min_m_s) + "-" + m_s(range.max_m_s) + " m/s: ";
  if (walked == SpeedWalked::kWarpedWithin) line += "the training mean's walk, ";
  if (walked == SpeedWalked::kCascadeBeyond)
    return line + "the model's own walk at that speed walks (alternating feet, each in stance, " +
           "no flight), kept";
  return line + "walked at " + m_s(plan.cascade_speed_m_s) + " m/s and played " +
         m_s(1 / plan.time_scale) + "x as fast (the model's own walk at " + m_s(speed_m_s) +
         " m/s does not walk; docs/locomotion.md, \"Speeds beyond the training\")";
}

bool is_walking(const LocomotionModel& model, const Motion& motion, double walking_speed_m_s) {
  const auto n = static_cast<std::size_t>(motion.frames());
  if (n < 3) return false;
  const double dt = model.frame_time_s;
  const FootLockTuning& tuning = model.tuning.foot_lock;
  std::array<std::vector<Eigen::Vector3d>, 2> toes;
  const std::array<Chain, 2> legs = {Chain::kRightLeg, Chain::kLeftLeg};
  for (std::size_t t = 0; t < n; ++t) {
    const Pose pose = forward_kinematics(model.skeleton, motion, static_cast<int>(t));
    for (std::size_t k = 0; k < 2; ++k)
      // The leg's last joint, the toe the foot lock holds (a validated model has legs).
      toes[k].push_back(model.meters_per_unit *
                        pose.world_p[static_cast<std::size_t>(model.chains.chain(legs[k]).back())]);
  }
  std::array<std::size_t, 2> contacts{};
  std::array<std::vector<bool>, 2> down;
  for (std::size_t k = 0; k < 2; ++k) {
    const FootTrack foot =
        foot_track(std::move(toes[k]), dt, model.floor_m, std::max(walking_speed_m_s, 0.1), tuning);
    const std::vector<ContactRun> runs = contact_runs(foot, dt, tuning);
    contacts[k] = runs.size();
    down[k].assign(n, false);
    for (const ContactRun& r : runs)
      for (Eigen::Index t = r.begin; t < r.end; ++t) down[k][static_cast<std::size_t>(t)] = true;
  }
  std::size_t flight = 0;
  std::array<std::size_t, 2> stance{};
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t k = 0; k < 2; ++k) stance[k] += down[k][t] ? 1 : 0;
    flight += down[0][t] || down[1][t] ? 0 : 1;
  }
  const auto fraction = [&](std::size_t frames) {
    return static_cast<double>(frames) / static_cast<double>(n);
  };
  const auto difference = static_cast<int>(contacts[0] > contacts[1] ? contacts[0] - contacts[1]
                                                                     : contacts[1] - contacts[0]);
  return difference <= kMaxContactCountDifference &&
         fraction(std::min(stance[0], stance[1])) >= kMinStanceFraction &&
         fraction(flight) <= kMaxFlightFraction;
}

Motion play_at_speed(const LocomotionModel& model, const Motion& motion, const SpeedPlan& plan) {
  if (plan.time_scale == 1) return motion;
  Motion played = motion;
  played.frame_time_s = motion.frame_time_s * plan.time_scale;
  return resample(model.skeleton, played, model.frame_time_s);
}

}  // namespace locoid
