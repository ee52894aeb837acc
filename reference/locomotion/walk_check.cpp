#include "reference/locomotion/walk_check.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace locoid {
namespace {

template <typename Signal>
TrainingRange training_range(const LocomotionModel& model, Signal signal) {
  TrainingRange range;
  for (const TrainingTrial& trial : model.trials) {
    const Eigen::MatrixXd m = signal(trial);
    if (range.lo.size() == 0) {
      range.lo = m.rowwise().minCoeff();
      range.hi = m.rowwise().maxCoeff();
    } else {
      range.lo = range.lo.cwiseMin(m.rowwise().minCoeff());
      range.hi = range.hi.cwiseMax(m.rowwise().maxCoeff());
    }
  }
  range.margin =
      (0.5 * (range.hi - range.lo)).cwiseMax(model.tuning.walk_check.training_range_margin_rad);
  return range;
}

[[noreturn]] void fail(const LocomotionModel& model, WalkDriver driver, const std::string& what) {
  if (driver == WalkDriver::kCapturedPelvis)
    throw std::runtime_error(
        "walk: the capture's pelvis drives the model outside what it learned: " + what +
        " (hint: the model walks like its training captures; a crouch, a run or a jump in the "
        "capture is not in it: walk only its walking part, locoid walk --pelvis-window START "
        "END)");
  std::ostringstream range;
  range << std::fixed << std::setprecision(2) << model.mean_speed_m_s;
  throw std::runtime_error(
      "walk: the synthesized walk leaves what the model learned: " + what +
      " (hint: walk nearer the training's speed, " + range.str() +
      " m/s on average, and its turns, or learn from captures that walk this speed and turn)");
}

std::string seconds(const LocomotionModel& model, Eigen::Index t) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << static_cast<double>(t) * model.frame_time_s << " s";
  return o.str();
}

void check_finite(const LocomotionModel& model, const Walk& walk, WalkDriver driver) {
  const auto finite = [&](const Eigen::MatrixXd& m, const char* name) {
    if (!m.allFinite()) fail(model, driver, std::string(name) + " holds NaN or Inf");
  };
  finite(walk.pelvis_position, "the pelvis position");
  finite(walk.heading_rad, "the heading");
  finite(walk.pelvis_rotation, "the pelvis rotation");
  for (const Eigen::MatrixXd& c : walk.chains) finite(c, "a chain");
}

void check_near_path(const LocomotionModel& model,
                     const Walk& walk,
                     const Eigen::Matrix3Xd& smooth_path,
                     WalkDriver driver) {
  const double tolerance = model.tuning.walk_check.pelvis_path_tolerance_m;
  for (Eigen::Index t = 0; t < smooth_path.cols(); ++t) {
    const double d = std::hypot(walk.pelvis_position(0, t) - smooth_path(0, t),
                                walk.pelvis_position(2, t) - smooth_path(2, t));
    if (d > tolerance)
      fail(model,
           driver,
           "frame " + std::to_string(t) + ": the pelvis is " + std::to_string(d) +
               " m from the path, expected at most " + std::to_string(tolerance) + " m");
  }
}

// "the pelvis" or "right_arm" with the joint of exp-map row r: "right_arm joint 'RightForeArm'
// (x)".
std::string component_name(const LocomotionModel& model,
                           const std::string& name,
                           const std::vector<int>* joints,
                           Eigen::Index r) {
  const std::string axis = std::string(" (") + "xyz"[r % 3] + ")";
  if (joints == nullptr || static_cast<std::size_t>(r / 3) >= joints->size()) return name + axis;
  const int joint = (*joints)[static_cast<std::size_t>(r / 3)];
  return name + " joint '" + model.skeleton.joint(joint).name + "'" + axis;
}

void check_in_range(const LocomotionModel& model,
                    const Eigen::MatrixXd& got,
                    const TrainingRange& range,
                    const std::string& name,
                    const std::vector<int>* joints,
                    WalkDriver driver) {
  for (Eigen::Index r = 0; r < got.rows(); ++r)
    for (Eigen::Index t = 0; t < got.cols(); ++t)
      if (got(r, t) < range.lo(r) - range.margin(r) || got(r, t) > range.hi(r) + range.margin(r))
        fail(model,
             driver,
             name + " exp-map component " + std::to_string(r) + ", frame " + std::to_string(t) +
                 " (" + seconds(model, t) + "), " + component_name(model, name, joints, r) + ": " +
                 std::to_string(got(r, t)) + " rad, expected within the training range [" +
                 std::to_string(range.lo(r)) + ", " + std::to_string(range.hi(r)) + "] +- " +
                 std::to_string(range.margin(r)));
}

}  // namespace

TrainingRanges training_ranges(const LocomotionModel& model) {
  TrainingRanges r;
  r.pelvis = training_range(
      model, [](const TrainingTrial& t) -> Eigen::MatrixXd { return t.pelvis_rotation; });
  for (Chain c : kAllChains)
    r.chains[c] = training_range(
        model, [c](const TrainingTrial& t) -> Eigen::MatrixXd { return t.chains[c]; });
  return r;
}

void check_walk(const LocomotionModel& model,
                const TrainingRanges& ranges,
                const Walk& walk,
                const Eigen::Matrix3Xd* smooth_path,
                WalkDriver driver) {
  check_finite(model, walk, driver);
  if (smooth_path != nullptr && smooth_path->cols() == walk.frames())
    check_near_path(model, walk, *smooth_path, driver);
  if (model.trials.empty()) return;
  check_in_range(model, walk.pelvis_rotation, ranges.pelvis, "the pelvis", nullptr, driver);
  for (Chain c : kAllChains)
    check_in_range(model,
                   walk.chains[c],
                   ranges.chains[c],
                   std::string(to_string(c)),
                   &model.chains.chain(c),
                   driver);
}

}  // namespace locoid
