#include "reference/locomotion/learn.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "reference/locomotion/cascade.hpp"
#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/lowpass.hpp"
#include "reference/locomotion/sub_model_identification.hpp"
#include "reference/locomotion/training_feet.hpp"
#include "reference/locomotion/turn_response.hpp"
#include "reference/locomotion/walking_part.hpp"

namespace locoid {
namespace {

void check_options(const std::vector<Capture>& input, const LearnOptions& options) {
  if (input.empty()) throw std::invalid_argument("learn: expected at least one capture, got none");
  if (!(options.frame_time_s >= 0 && std::isfinite(options.frame_time_s)))
    throw std::invalid_argument("learn: expected a frame time >= 0, got " +
                                std::to_string(options.frame_time_s));
  validate_tuning(options.tuning, "learn");
}

// Stage 1: every capture at the model's frame time, with the first capture's layout and rate.
std::vector<Capture> captures_at_rate(const std::vector<Capture>& input,
                                      const LearnOptions& options) {
  std::vector<Capture> captures;
  for (const Capture& c : input) {
    check_same_layout(input.front().skeleton, input.front().name, c.skeleton, "learn: " + c.name);
    captures.push_back(at_frame_time(c, options.frame_time_s));
    const double first = captures.front().motion.frame_time_s;
    if (std::abs(captures.back().motion.frame_time_s - first) > kFrameTimeToleranceS)
      throw std::invalid_argument("learn: " + c.name + ": expected the frame time of " +
                                  captures.front().name + " (" + std::to_string(first) +
                                  " s), got " +
                                  std::to_string(captures.back().motion.frame_time_s) +
                                  " s (hint: resample all with --fps)");
  }
  return captures;
}

// Stage 2: what the model drives, in which unit, at which rate.
LocomotionModel model_frame(const Capture& first, const LearnOptions& options) {
  LocomotionModel model;
  model.skeleton = first.skeleton;
  model.chains = assign_chains(first.skeleton, &first.motion);
  check_drivable(model.skeleton, model.chains, "learn: " + first.name);
  model.lower_neck = lower_neck_position(model.skeleton, model.chains);
  const UnitsEstimate units = estimate_units(first.skeleton, first.motion, model.chains);
  model.meters_per_unit = units.meters_per_unit;
  model.unit = units.unit;
  model.frame_time_s = first.motion.frame_time_s;
  model.tuning = options.tuning;
  return model;
}

// Stage 3: the step frequency from the pelvis bob (the vertical oscillation is at the step
// frequency), and the preprocessing cutoff from it.
void estimate_gait_rates(LocomotionModel& model, const std::vector<PreparedCapture>& captures) {
  std::vector<Eigen::VectorXd> heights;
  for (const PreparedCapture& c : captures) {
    if (c.pelvis_position.cols() < 4)
      throw std::invalid_argument("learn: " + c.capture.name +
                                  ": expected a walk of many frames, got " +
                                  std::to_string(c.pelvis_position.cols()));
    heights.push_back(c.pelvis_position.row(1).transpose());
  }
  const GaitTuning& g = model.tuning.gait;
  const double max_hz = std::min(g.step_band_max_hz, 0.45 / model.frame_time_s);
  model.step_frequency_hz =
      dominant_frequency_hz(heights, model.frame_time_s, g.step_band_min_hz, max_hz);
  model.cutoff_hz = g.cutoff_per_step_frequency * model.step_frequency_hz;
}

// The experiments of every sub-model (one per capture) and each capture's heading.
struct TrainingSet {
  std::array<std::vector<Experiment>, kSubModelCount> experiments;
  std::vector<Eigen::VectorXd> headings;
};

// Stage 4: the signals of every capture as experiments, trials, the template frame and the means.
TrainingSet training_set(LocomotionModel& model, const std::vector<PreparedCapture>& captures) {
  TrainingSet set;
  model.template_frame = Eigen::VectorXd::Zero(model.skeleton.channel_count());
  ExpMapReference reference;
  double frames = 0, height_sum = 0, speed_sum = 0;
  for (const PreparedCapture& p : captures) {
    const Capture& c = p.capture;
    // The first capture's first frame picks every joint's exp-map branch for all of them.
    const GaitSignals g = extract_gait_signals(p,
                                               model.chains,
                                               model.meters_per_unit,
                                               model.cutoff_hz,
                                               "learn: " + c.name,
                                               model.trials.empty() ? nullptr : &reference);
    if (model.trials.empty()) {
      reference.pelvis = g.pelvis_rotation.col(0);
      for (Chain k : kAllChains) reference.chains[k] = g.chains[k].col(0);
    }
    set.headings.push_back(g.path.heading_rad);
    std::array<Experiment, kSubModelCount> e =
        sub_model_experiments(g, model.lower_neck, model.frame_time_s);
    for (std::size_t k = 0; k < kSubModelCount; ++k) set.experiments[k].push_back(std::move(e[k]));
    TrainingTrial trial;
    trial.name = c.name;
    trial.speed_m_s = mean_horizontal_speed(g.path.smooth, model.frame_time_s);
    trial.first_frame = p.first_frame;
    trial.capture_frames = p.capture_frames;
    trial.zigzag_local = g.path.zigzag_local;
    trial.pelvis_rotation = g.pelvis_rotation;
    trial.chains = g.chains;
    model.trials.push_back(std::move(trial));
    model.template_frame += c.motion.values.colwise().sum().transpose();
    frames += static_cast<double>(c.motion.frames());
    height_sum += g.path.smooth.row(1).sum();
    speed_sum += model.trials.back().speed_m_s;
  }
  model.template_frame /= frames;
  model.pelvis_height_m = height_sum / frames;
  model.mean_speed_m_s = speed_sum / static_cast<double>(captures.size());
  return set;
}

// Stage 5b: the turn response on what PS leaves unexplained in each trial (from its identified
// x0), fitted on the slow parts: a turn lasts seconds, and what PS leaves at the gait
// frequencies is its error on the gait, which no turn input explains (it only dilutes the share
// of the residual a turn row explains, TurnTuning::min_explained).
void fit_turn_response(LocomotionModel& model, const TrainingSet& set) {
  const SubModel& ps = model.sub(SubModelId::kPs);
  std::vector<Eigen::MatrixXd> residuals, turns;
  for (std::size_t j = 0; j < model.trials.size(); ++j) {
    const Experiment& e = set.experiments[static_cast<std::size_t>(SubModelId::kPs)][j];
    residuals.push_back(e.y - simulate_sub_model(ps, e.u, ps.x0[j]));
    turns.push_back(turn_inputs(e.u, set.headings[j], model.frame_time_s));
  }
  model.turn_input_limit = turn_input_limit(turns);
  for (std::size_t j = 0; j < model.trials.size(); ++j) {
    residuals[j] = zero_phase_lowpass(residuals[j], model.cutoff_hz, model.frame_time_s);
    turns[j] = zero_phase_lowpass(turns[j], model.cutoff_hz, model.frame_time_s);
  }
  model.turn_gain = fit_turn_gain(residuals, turns, model.frame_time_s, model.tuning.turn);
  model.turn_response_limit = turn_response_limit(model.turn_gain, turns);
}

// Stage 5a (LearnOptions::cascade_training): the inputs of step `step`'s sub-models replaced in
// every trial by their source's simulated output (from its identified x0). S1..S3 are trained
// on PS's output without the turn response: trained with it, the Bandai model walked the 0.8 m/s
// line with its stance toes at 22.5 cm/s against 13.9, and the 180 deg arc at 22.4 against 12.1
// (synthesis/bandai), for turns about the same (pelvis 1.8 deg into the 90 deg arc either way,
// lean 1.8 against 1.4 deg).
void feed_cascade_step(int step, const LocomotionModel& model, TrainingSet& set) {
  for (const CascadeInput input : {CascadeInput::kPelvisRotation, CascadeInput::kLowerNeck}) {
    bool used = false;
    for (const CascadeLink& link : kCascade) used |= link.step == step && link.input == input;
    if (!used) continue;
    const SubModelId source = input_source(input);
    const auto k = static_cast<std::size_t>(source);
    const Eigen::Index first_row = input_first_row(input, model.lower_neck);
    for (std::size_t j = 0; j < model.trials.size(); ++j) {
      const Eigen::MatrixXd y =
          simulate_sub_model(model.models[k], set.experiments[k][j].u, model.models[k].x0[j]);
      for (const CascadeLink& link : kCascade)
        if (link.step == step && link.input == input)
          set.experiments[static_cast<std::size_t>(link.id)][j].u = y.middleRows(first_row, 3);
    }
  }
}

}  // namespace

LocomotionModel learn_locomotion(const std::vector<Capture>& input, const LearnOptions& options) {
  SerialCommunicator one;
  return learn_locomotion(input, options, one);
}

LocomotionModel learn_locomotion(
    const std::vector<Capture>& input,
    const LearnOptions& options,
    Communicator& comm,
    const std::function<void(std::size_t identified, const std::string& identifying)>& progress) {
  check_options(input, options);
  const std::vector<Capture> captures = captures_at_rate(input, options);
  LocomotionModel model = model_frame(captures.front(), options);
  std::vector<PreparedCapture> prepared;
  for (const Capture& c : captures)
    for (PreparedCapture& part : walking_parts(pose_pelvis(c, model.chains.pelvis),
                                               model.chains,
                                               model.meters_per_unit,
                                               "learn: " + c.name))
      prepared.push_back(std::move(part));
  estimate_gait_rates(model, prepared);
  TrainingSet set = training_set(model, prepared);
  const SubModelSizes sizes{options.orders, options.block_rows};
  std::size_t identified = 0;
  for (int step = 0; step < kCascadeSteps; ++step) {
    if (step > 0 && options.cascade_training) feed_cascade_step(step, model, set);
    std::string names;
    std::size_t count = 0;
    for (const CascadeLink& link : kCascade)
      if (link.step == step) {
        names += (names.empty() ? "" : ", ") + std::string(to_string(link.id));
        ++count;
      }
    if (progress) progress(identified, names);
    identified += count;
    identify_cascade_step(
        step, set.experiments, sizes, model.tuning.gait.state_memory_s, model, comm);
    if (step == 0) fit_turn_response(model, set);
  }
  model.floor_m = training_floor_m(model);
  const TrainingFeet feet = training_feet(model);
  model.stance_height_m = feet.stance_height_m;
  model.swing_height_m = feet.swing_height_m;
  validate_locomotion_model(model);
  if (progress) progress(identified, "");
  return model;
}

}  // namespace locoid
