#include "reference/locomotion/initial_states.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "reference/ident/initial_state.hpp"

namespace locoid {

InitialStates zero_initial_states(const LocomotionModel& model) {
  InitialStates x0;
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    x0.x0[k] = Eigen::VectorXd::Zero(model.models[k].model.states());
  return x0;
}

std::size_t nearest_trial(const LocomotionModel& model, double speed_m_s) {
  std::size_t best = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < model.trials.size(); ++j) {
    const double gap = std::abs(model.trials[j].speed_m_s - speed_m_s);
    if (gap < best_gap) {
      best_gap = gap;
      best = j;
    }
  }
  return best;
}

InitialStates trial_initial_states(const LocomotionModel& model, std::size_t trial) {
  InitialStates x0;
  for (std::size_t k = 0; k < kSubModelCount; ++k) x0.x0[k] = model.models[k].x0.at(trial);
  return x0;
}

InitialStates start_pose_initial_states(const LocomotionModel& model, const GaitSignals& clip) {
  const std::array<Experiment, kSubModelCount> data =
      sub_model_experiments(clip, model.lower_neck, model.frame_time_s);
  InitialStates x0;
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    const SubModel& s = model.models[k];
    if (data[k].samples() < s.block_rows)
      throw std::invalid_argument(
          std::string("walk: start pose: ") + to_string(static_cast<SubModelId>(k)) +
          " needs s = " + std::to_string(s.block_rows) + " frames for eq. (16), the clip has " +
          std::to_string(data[k].samples()) +
          " (hint: give a start clip of at least that many frames)");
    Experiment centred{data[k].u.colwise() - s.operating_point.u_mean,
                       data[k].y.colwise() - s.operating_point.y_mean};
    x0.x0[k] = initial_state_eq16(s.model, centred, s.block_rows).x0;
  }
  return x0;
}

}  // namespace locoid
