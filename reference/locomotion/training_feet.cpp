#include "reference/locomotion/training_feet.hpp"

#include <algorithm>
#include <cmath>

#include "reference/locomotion/contacts.hpp"
#include "reference/locomotion/gait_signals.hpp"

namespace locoid {
namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// One swing's toe heights above the floor at the bins' middles: linear through the frames of the
// swing [s, e) at phase (t - s + 1) / (e - s + 1) (lock_targets' phase), with the contacts'
// frames s - 1 and e at phases 0 and 1.
Eigen::VectorXd swing_samples(const std::vector<Eigen::Vector3d>& toe,
                              std::size_t s,
                              std::size_t e,
                              double floor_m) {
  const double span = static_cast<double>(e - s + 1);
  Eigen::VectorXd out(kSwingProfileBins);
  for (Eigen::Index k = 0; k < kSwingProfileBins; ++k) {
    const double at = (static_cast<double>(k) + 0.5) / static_cast<double>(kSwingProfileBins);
    const double x = at * span;  // frames after s - 1
    const auto i = static_cast<std::size_t>(std::floor(x));
    const double w = x - static_cast<double>(i);
    const double a = toe[s - 1 + i].y(), b = toe[std::min(s + i, e)].y();
    out(k) = (1 - w) * a + w * b - floor_m;
  }
  return out;
}

// Each training trial's feet with their contacts by the walk's own rules (contacts.hpp) at the
// trial's speed.
struct TrialFoot {
  FootTrack track;
  std::vector<ContactRun> runs;
};
std::vector<TrialFoot> training_contacts(const LocomotionModel& model) {
  const FootLockTuning& o = model.tuning.foot_lock;
  std::vector<TrialFoot> out;
  for (const TrainingToes& trial : training_toes(model)) {
    const double speed = std::max(trial.speed_m_s, 0.1);  // foot_lock's least walking speed
    std::array<FootTrack, 2> feet;
    for (std::size_t k = 0; k < 2; ++k)
      feet[k] = foot_track(trial.toe[k], model.frame_time_s, model.floor_m, speed, o);
    add_support_contacts(feet, model.floor_m, speed, o);
    for (FootTrack& foot : feet) {
      std::vector<ContactRun> runs = contact_runs(foot, model.frame_time_s, o);
      out.push_back({std::move(foot), std::move(runs)});
    }
  }
  return out;
}

}  // namespace

Motion trial_motion(const LocomotionModel& model, const TrainingTrial& trial) {
  Eigen::Matrix3Xd pelvis = trial.zigzag_local;
  pelvis.row(1).array() += model.pelvis_height_m;
  for (Eigen::Index t = 0; t < trial.frames(); ++t)
    pelvis(2, t) += trial.speed_m_s * model.frame_time_s * static_cast<double>(t);
  return compose_motion(model.skeleton,
                        model.chains,
                        model.template_frame,
                        model.meters_per_unit,
                        model.frame_time_s,
                        pelvis,
                        Eigen::VectorXd::Zero(trial.frames()),
                        trial.pelvis_rotation,
                        trial.chains);
}

std::vector<TrainingToes> training_toes(const LocomotionModel& model) {
  std::vector<TrainingToes> out;
  const std::array<int, 2> feet = {model.chains.chain(Chain::kRightLeg).back(),
                                   model.chains.chain(Chain::kLeftLeg).back()};
  for (const TrainingTrial& trial : model.trials) {
    const Motion m = trial_motion(model, trial);
    TrainingToes toes{{}, trial.speed_m_s};
    for (int f = 0; f < m.frames(); ++f) {
      const Pose pose = forward_kinematics(model.skeleton, m, f);
      for (std::size_t k = 0; k < 2; ++k)
        toes.toe[k].push_back(model.meters_per_unit *
                              pose.world_p[static_cast<std::size_t>(feet[k])]);
    }
    out.push_back(std::move(toes));
  }
  return out;
}

double training_floor_m(const LocomotionModel& model) {
  std::vector<double> floors;
  for (const TrainingToes& trial : training_toes(model)) {
    std::vector<double> h;
    for (const auto& foot : trial.toe)
      for (const Eigen::Vector3d& p : foot) h.push_back(p.y());
    floors.push_back(percentile(h, model.tuning.foot_lock.floor_percentile));
  }
  return floors.empty() ? 0.0 : percentile(floors, 0.5);
}

TrainingFeet training_feet(const LocomotionModel& model) {
  std::vector<Eigen::VectorXd> swings;
  std::vector<double> durations, stance;
  for (const TrialFoot& foot : training_contacts(model)) {
    const std::vector<ContactRun>& runs = foot.runs;
    for (const ContactRun& run : runs)
      for (Eigen::Index t = run.core_begin; t < run.core_end; ++t)
        stance.push_back(foot.track.toe[static_cast<std::size_t>(t)].y() - model.floor_m);
    for (std::size_t r = 0; r + 1 < runs.size(); ++r) {
      const auto s = static_cast<std::size_t>(runs[r].end);
      const auto e = static_cast<std::size_t>(runs[r + 1].begin);
      if (s == 0 || e <= s) continue;
      swings.push_back(swing_samples(foot.track.toe, s, e, model.floor_m));
      durations.push_back(static_cast<double>(e - s));
    }
  }
  TrainingFeet feet;
  feet.stance_height_m = stance.empty() ? 0.0 : std::max(0.0, percentile(stance, 0.5));
  feet.swing_height_m = Eigen::VectorXd::Zero(kSwingProfileBins);
  if (swings.empty()) return feet;
  const double typical = percentile(durations, 0.5);
  for (Eigen::Index k = 0; k < kSwingProfileBins; ++k) {
    std::vector<double> h;
    for (std::size_t i = 0; i < swings.size(); ++i)
      if (durations[i] <= 2 * typical && durations[i] >= 0.5 * typical) h.push_back(swings[i](k));
    feet.swing_height_m(k) = std::max(0.0, percentile(h, 0.5));
  }
  return feet;
}

double swing_height_at(const Eigen::VectorXd& profile_m, double phase) {
  const auto n = static_cast<double>(profile_m.size());
  if (profile_m.size() == 0) return 0;
  const double x = std::clamp(phase * n - 0.5, 0.0, n - 1);
  const auto i = static_cast<Eigen::Index>(std::floor(x));
  const Eigen::Index j = std::min<Eigen::Index>(i + 1, profile_m.size() - 1);
  const double w = x - static_cast<double>(i);
  return (1 - w) * profile_m(i) + w * profile_m(j);
}

}  // namespace locoid
