#include "reference/locomotion/zigzag.hpp"

#include <limits>
#include <numbers>

#include "reference/ident/initial_state.hpp"
#include "reference/locomotion/gait_oscillator.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/initial_states.hpp"

namespace locoid {
namespace {

// One stride (two steps) at the model's step frequency, in radians per frame.
double stride_rad(const LocomotionModel& model) {
  return std::numbers::pi * model.step_frequency_hz * model.frame_time_s;
}

}  // namespace

TrialZigzag fit_trial_zigzag(const LocomotionModel& model,
                             std::size_t trial,
                             const OscillatorTuning& tuning) {
  const SubModel& pre = model.sub(SubModelId::kPreprocessing);
  const TrainingTrial& t = model.trials.at(trial);
  const Experiment record{Eigen::MatrixXd(0, t.frames()),
                          t.zigzag_local.colwise() - pre.operating_point.y_mean};
  TrialZigzag fit;
  fit.trial = trial;
  double least = std::numeric_limits<double>::infinity();
  const auto search = [&](double from, double to, double step) {
    for (double r = from; r <= to + 1e-12; r += step) {
      const StateSpaceModel m = sustained_oscillator(pre.model, stride_rad(model), r);
      const Eigen::VectorXd x = initial_state_least_squares(m, record).x0;
      const double residual = (simulate_free(m, x, t.frames()) - record.y).squaredNorm();
      if (residual < least) {
        least = residual;
        fit.z0 = x;
        fit.frequency_ratio = r;
      }
    }
  };
  search(tuning.trial_ratio_min, tuning.trial_ratio_max, tuning.trial_ratio_coarse_step);
  const double coarse = fit.frequency_ratio;
  search(coarse - tuning.trial_ratio_coarse_step,
         coarse + tuning.trial_ratio_coarse_step,
         tuning.trial_ratio_fine_step);
  return fit;
}

Eigen::Matrix3Xd synthesize_zigzag(const LocomotionModel& model,
                                   double speed,
                                   Eigen::Index frames,
                                   const OscillatorTuning& tuning) {
  const SubModel& pre = model.sub(SubModelId::kPreprocessing);
  const std::size_t j = nearest_trial(model, speed);
  const double f0 = model.step_frequency_hz;
  const TrialZigzag fit = fit_trial_zigzag(model, j, tuning);
  const double speed_ratio =
      step_frequency_at(speed, model.mean_speed_m_s, f0, tuning.step_frequency_speed_exponent) / f0;
  Eigen::MatrixXd zigzag = simulate_free(
      sustained_oscillator(pre.model, stride_rad(model), speed_ratio), fit.z0, frames);
  const double f = f0 * speed_ratio, f_trial = f0 * fit.frequency_ratio;
  zigzag.row(1) *= bob_amplitude_ratio(speed / f, model.trials[j].speed_m_s / f_trial);
  zigzag.colwise() += pre.operating_point.y_mean;
  return zigzag;
}

Eigen::Matrix3Xd free_zigzag(const LocomotionModel& model,
                             const Eigen::VectorXd& z0,
                             Eigen::Index frames) {
  const SubModel& pre = model.sub(SubModelId::kPreprocessing);
  Eigen::MatrixXd zigzag = simulate_free(pre.model, z0, frames);
  zigzag.colwise() += pre.operating_point.y_mean;
  return zigzag;
}

PelvisTrajectory add_zigzag(const PelvisTrajectory& smooth, const Eigen::Matrix3Xd& zigzag) {
  PelvisTrajectory X{Eigen::Matrix3Xd(3, smooth.frames()), smooth.heading_rad};
  for (Eigen::Index t = 0; t < X.frames(); ++t)
    X.position.col(t) =
        smooth.position.col(t) + heading_rotation(smooth.heading_rad(t)) * zigzag.col(t);
  return X;
}

}  // namespace locoid
