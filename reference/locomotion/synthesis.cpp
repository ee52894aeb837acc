#include "reference/locomotion/synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "reference/ident/initial_state.hpp"
#include "reference/locomotion/gait_oscillator.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/turn_response.hpp"
#include "reference/locomotion/warmup_past.hpp"

namespace locoid {
namespace {

void check_states(const LocomotionModel& model, const InitialStates& x0) {
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    if (x0.x0[k].size() != model.models[k].model.states())
      throw std::invalid_argument(std::string("walk: initial state of ") +
                                  to_string(static_cast<SubModelId>(k)) + ": expected " +
                                  std::to_string(model.models[k].model.states()) +
                                  " entries, got " + std::to_string(x0.x0[k].size()));
}

// The walk without its first k frames.
Walk drop_start(const Walk& w, Eigen::Index k) {
  const Eigen::Index N = w.pelvis_position.cols() - k;
  Walk out;
  out.pelvis_position = w.pelvis_position.rightCols(N);
  out.heading_rad = w.heading_rad.tail(N);
  out.pelvis_rotation = w.pelvis_rotation.rightCols(N);
  for (std::size_t c = 0; c < 5; ++c) out.chains[c] = w.chains[c].rightCols(N);
  return out;
}

// Where a training trial's own step frequency is searched, relative to the model's, and how
// finely: the procedural trials' fitted ratios were 0.80-1.00 (seed 5). A coarse grid, then a
// fine one about its best: the residual's basin is about 1 / strides wide (10 % for a 10-stride
// trial), and a 0.25 % step is a twentieth of a stride's phase over 20 strides. 53 fits instead
// of 141 on one 0.5 % grid, with the same walks (synthesis/* scores equal to 1e-11).
constexpr std::pair<double, double> kTrialStepBand = {0.7, 1.4};
constexpr double kTrialStepCoarse = 0.02;
constexpr double kTrialStepFine = 0.0025;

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
  range.margin = (0.5 * (range.hi - range.lo)).cwiseMax(kTrainingRangeMarginRad);
  return range;
}

}  // namespace

Eigen::MatrixXd simulate_sub_model(const SubModel& s,
                                   const Eigen::Ref<const Eigen::MatrixXd>& u,
                                   const Eigen::VectorXd& x0) {
  const Eigen::MatrixXd centred = u.colwise() - s.operating_point.u_mean;
  Eigen::MatrixXd y = simulate(s.model, centred, x0);
  y.colwise() += s.operating_point.y_mean;
  return y;
}

InitialStates zero_initial_states(const LocomotionModel& model) {
  InitialStates x0;
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    x0.x0[k] = Eigen::VectorXd::Zero(model.models[k].model.states());
  return x0;
}

InitialStates nearest_trial_initial_states(const LocomotionModel& model,
                                           double speed_m_s,
                                           std::size_t* trial) {
  std::size_t best = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < model.trials.size(); ++j) {
    const double gap = std::abs(model.trials[j].speed_m_s - speed_m_s);
    if (gap < best_gap) {
      best_gap = gap;
      best = j;
    }
  }
  InitialStates x0;
  for (std::size_t k = 0; k < kSubModelCount; ++k) x0.x0[k] = model.models[k].x0.at(best);
  if (trial != nullptr) *trial = best;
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

Walk walk_from_pelvis(const LocomotionModel& model,
                      const Eigen::Matrix3Xd& pelvis_position,
                      const Eigen::VectorXd& heading_rad,
                      const InitialStates& x0,
                      Eigen::Index warmup_frames) {
  check_states(model, x0);
  if (heading_rad.size() != pelvis_position.cols())
    throw std::invalid_argument("walk: expected one heading per pelvis position (" +
                                std::to_string(pelvis_position.cols()) + "), got " +
                                std::to_string(heading_rad.size()));
  const Eigen::Index k =
      std::max<Eigen::Index>(0, std::min(warmup_frames, pelvis_position.cols() - 1));
  if (k > 0) {
    const ExtendedTrajectory past =
        captured_past(pelvis_position, heading_rad, k, model.frame_time_s, stride_frames(model));
    return drop_start(walk_from_pelvis(model, past.position, past.heading_rad, x0, 0), k);
  }
  const auto x = [&x0](SubModelId id) { return x0.x0[static_cast<std::size_t>(id)]; };
  Walk w;
  w.pelvis_position = pelvis_position;
  w.heading_rad = heading_rad;
  const Eigen::MatrixXd ps_inputs =
      pelvis_motion_inputs(pelvis_position, heading_rad, model.frame_time_s);
  // S1..S3 are driven by PS alone, as they were trained (learn.cpp); the turn response turns the
  // pelvis, and the trunk with it, while the hips take it back (turn_hips_back).
  const Eigen::MatrixXd ps_rotation =
      simulate_sub_model(model.sub(SubModelId::kPs), ps_inputs, x(SubModelId::kPs));
  w.chains[0] = simulate_sub_model(model.sub(SubModelId::kS1), ps_rotation, x(SubModelId::kS1));
  w.chains[1] = simulate_sub_model(model.sub(SubModelId::kS2), ps_rotation, x(SubModelId::kS2));
  w.chains[2] = simulate_sub_model(model.sub(SubModelId::kS3), ps_rotation, x(SubModelId::kS3));
  w.pelvis_rotation = ps_rotation;
  if (!model.turn_gain.isZero()) {
    w.pelvis_rotation +=
        model.turn_gain * clamp_turn_inputs(turn_inputs(ps_inputs, heading_rad, model.frame_time_s),
                                            model.turn_input_limit);
    turn_hips_back(model, ps_rotation, w.pelvis_rotation, w.chains);
  }
  const Eigen::MatrixXd neck = w.chains[2].middleRows(3 * model.lower_neck, 3);
  w.chains[3] = simulate_sub_model(model.sub(SubModelId::kS4), neck, x(SubModelId::kS4));
  w.chains[4] = simulate_sub_model(model.sub(SubModelId::kS5), neck, x(SubModelId::kS5));
  return w;
}

Eigen::Index pelvis_warmup_frames(const LocomotionModel& model) { return 2 * stride_frames(model); }

Replay replay_capture(const LocomotionModel& model, const Capture& capture) {
  Replay r;
  r.signals = model_signals(model, capture, &r.truth);
  r.walk = walk_from_pelvis(model,
                            r.signals.pelvis_position,
                            r.signals.path.heading_rad,
                            zero_initial_states(model),
                            pelvis_warmup_frames(model));
  return r;
}

Walk walk_along_smooth_path(const LocomotionModel& model,
                            const Eigen::Matrix3Xd& smooth_path,
                            const Eigen::VectorXd& heading_rad,
                            const InitialStates& x0,
                            Eigen::Index warmup_frames,
                            ZigzagOscillator oscillator) {
  check_states(model, x0);
  if (heading_rad.size() != smooth_path.cols())
    throw std::invalid_argument("walk: expected one heading per path point (" +
                                std::to_string(smooth_path.cols()) + "), got " +
                                std::to_string(heading_rad.size()));
  const Eigen::Index k = std::max<Eigen::Index>(0, std::min(warmup_frames, smooth_path.cols() - 1));
  if (k > 0) {
    const ExtendedTrajectory past = reflected_past(smooth_path, heading_rad, k);
    return drop_start(
        walk_along_smooth_path(model, past.position, past.heading_rad, x0, 0, oscillator), k);
  }
  const SubModel& pre = model.sub(SubModelId::kPreprocessing);
  Eigen::MatrixXd zigzag;
  const double speed = mean_horizontal_speed(smooth_path, model.frame_time_s);
  if (oscillator == ZigzagOscillator::kSustained && speed > 0 && !model.trials.empty()) {
    // The state: least squares of the sustained model, at that trial's own step frequency, on
    // the zig-zag of the training trial nearest in speed. The trial's frequency ratio is the one
    // whose fit leaves the least residual (a grid over kTrialStepBand), not the relation's for
    // its speed: the model's step frequency is the peak of all trials' periodograms, not the
    // cadence at their mean speed, and a trial's own cadence is off the relation by its step
    // length; fitted at a frequency a few per cent off, the oscillation drifts out of phase over
    // the trial and the least squares shrinks it. Measured on 8 procedural trials (seed 5), 12 m
    // at 1.3 m/s from each trial in turn: at the relation's ratio the fits left 48-98 % of the
    // zig-zag unexplained and five of the eight walks stepped short (step x cadence 0.55-0.78
    // of the speed, stance toes at 26-148 cm/s); at the fitted ratio 6-17 % and 0.96-1.11,
    // stance toes at <= 6 cm/s. Its identified
    // x0 is not the start: it was fitted to the decaying free response, which starts the
    // fast-decaying harmonics large so that their average over the trial is right; on the unit
    // circle they would stay that large (Bandai: knee range 74-82 degrees, captures 68).
    const double f0 = model.step_frequency_hz;
    const double stride_rad = std::numbers::pi * f0 * model.frame_time_s;
    const auto ratio = [&](double v) {
      return step_frequency_at(v, model.mean_speed_m_s, f0) / f0;
    };
    std::size_t j = 0;
    nearest_trial_initial_states(model, speed, &j);
    const TrainingTrial& trial = model.trials[j];
    const Experiment record{Eigen::MatrixXd(0, trial.frames()),
                            trial.zigzag_local.colwise() - pre.operating_point.y_mean};
    Eigen::VectorXd z0;
    double least = std::numeric_limits<double>::infinity(), best_ratio = 1;
    const auto search = [&](double from, double to, double step) {
      for (double r = from; r <= to + 1e-12; r += step) {
        const StateSpaceModel m = sustained_oscillator(pre.model, stride_rad, r);
        const Eigen::VectorXd x = initial_state_least_squares(m, record).x0;
        const double residual = (simulate_free(m, x, trial.frames()) - record.y).squaredNorm();
        if (residual < least) {
          least = residual;
          z0 = x;
          best_ratio = r;
        }
      }
    };
    search(kTrialStepBand.first, kTrialStepBand.second, kTrialStepCoarse);
    search(best_ratio - kTrialStepCoarse, best_ratio + kTrialStepCoarse, kTrialStepFine);
    const double speed_ratio = ratio(speed);
    zigzag = simulate_free(
        sustained_oscillator(pre.model, stride_rad, speed_ratio), z0, smooth_path.cols());
    // The bob follows the step length (bob_amplitude_ratio), from the trial's own step (its
    // speed over its fitted step frequency) to the commanded one. The sway does not: scaled as
    // a linear inverted pendulum's, (1 - sech(omega / 2 f)) (Hof et al. 2005; 1.25 at 0.8 m/s,
    // 0.76 at 1.6 on Bandai), PS took the sway for another step and the stance toes slid
    // (Bandai 0.8 / 1.6 m/s lines: 61 / 83 cm/s against 0, step x cadence 0.69 of the speed at
    // 1.6).
    const double f = f0 * speed_ratio, f_trial = f0 * best_ratio;
    zigzag.row(1) *= bob_amplitude_ratio(speed / f, trial.speed_m_s / f_trial);
  } else {
    // The output-only model of eq. (20): X_tilde_t = C A^t z0 + y_mean.
    zigzag = simulate_free(
        pre.model, x0.x0[static_cast<std::size_t>(SubModelId::kPreprocessing)], smooth_path.cols());
  }
  zigzag.colwise() += pre.operating_point.y_mean;
  Eigen::Matrix3Xd X(3, smooth_path.cols());
  for (Eigen::Index t = 0; t < X.cols(); ++t)
    X.col(t) = smooth_path.col(t) + heading_rotation(heading_rad(t)) * zigzag.col(t);
  return walk_from_pelvis(model, X, heading_rad, x0);
}

TrainingRange pelvis_training_range(const LocomotionModel& model) {
  return training_range(
      model, [](const TrainingTrial& t) -> Eigen::MatrixXd { return t.pelvis_rotation; });
}

TrainingRange chain_training_range(const LocomotionModel& model, Chain chain) {
  const auto c = static_cast<std::size_t>(chain);
  return training_range(model,
                        [c](const TrainingTrial& t) -> Eigen::MatrixXd { return t.chains[c]; });
}

void check_walk(const LocomotionModel& model,
                const Walk& walk,
                const Eigen::Matrix3Xd* smooth_path,
                WalkDriver driver) {
  const auto fail = [driver](const std::string& what) {
    if (driver == WalkDriver::kCapturedPelvis)
      throw std::runtime_error(
          "walk: the capture's pelvis drives the model outside what it learned: " + what +
          " (hint: the model walks like its training captures; a crouch, a run or a jump in the "
          "capture is not in it: walk only its walking part, locoid walk --pelvis-window START "
          "END)");
    throw std::runtime_error("walk: the synthesized walk diverges: " + what +
                             " (hint: the model may be unstable, e.g. learned from few or short "
                             "captures; try learn --fps 30 or more captures)");
  };
  const auto finite = [&](const Eigen::MatrixXd& m, const char* name) {
    if (!m.allFinite()) fail(std::string(name) + " holds NaN or Inf");
  };
  finite(walk.pelvis_position, "the pelvis position");
  finite(walk.heading_rad, "the heading");
  finite(walk.pelvis_rotation, "the pelvis rotation");
  for (const Eigen::MatrixXd& c : walk.chains) finite(c, "a chain");
  if (smooth_path != nullptr && smooth_path->cols() == walk.pelvis_position.cols())
    for (Eigen::Index t = 0; t < smooth_path->cols(); ++t) {
      const double d = std::hypot(walk.pelvis_position(0, t) - (*smooth_path)(0, t),
                                  walk.pelvis_position(2, t) - (*smooth_path)(2, t));
      if (d > kPelvisPathToleranceM)
        fail("frame " + std::to_string(t) + ": the pelvis is " + std::to_string(d) +
             " m from the path, expected at most " + std::to_string(kPelvisPathToleranceM) + " m");
    }
  const auto seconds = [&model](Eigen::Index t) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(2) << static_cast<double>(t) * model.frame_time_s << " s";
    return o.str();
  };
  const auto in_range =
      [&](const Eigen::MatrixXd& got, const TrainingRange& range, const std::string& name) {
        const Eigen::VectorXd &lo = range.lo, &hi = range.hi;
        for (Eigen::Index r = 0; r < got.rows(); ++r) {
          const double margin = std::max(0.5 * (hi(r) - lo(r)), kTrainingRangeMarginRad);
          for (Eigen::Index t = 0; t < got.cols(); ++t)
            if (got(r, t) < lo(r) - margin || got(r, t) > hi(r) + margin)
              fail(name + " exp-map component " + std::to_string(r) + ", frame " +
                   std::to_string(t) + " (" + seconds(t) + "): " + std::to_string(got(r, t)) +
                   " rad, expected within the training range [" + std::to_string(lo(r)) + ", " +
                   std::to_string(hi(r)) + "] +- " + std::to_string(margin));
        }
      };
  if (model.trials.empty()) return;
  in_range(walk.pelvis_rotation, pelvis_training_range(model), "the pelvis");
  for (Chain c : kAllChains)
    in_range(walk.chains[static_cast<std::size_t>(c)],
             chain_training_range(model, c),
             std::string(to_string(c)));
}

Motion walk_motion(const LocomotionModel& model, const Walk& walk) {
  return compose_motion(model.skeleton,
                        model.chains,
                        model.template_frame,
                        model.meters_per_unit,
                        model.frame_time_s,
                        walk.pelvis_position,
                        walk.heading_rad,
                        walk.pelvis_rotation,
                        walk.chains);
}

}  // namespace locoid
