#include "reference/locomotion/learn.hpp"

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/lowpass.hpp"
#include "reference/locomotion/sub_model_exchange.hpp"
#include "reference/locomotion/synthesis.hpp"
#include "reference/locomotion/turn_response.hpp"
#include "reference/skeleton/motion_ops.hpp"

namespace locoid {
namespace {

// Step frequencies of walking (about 1.6-2.2 Hz) lie well inside this band.
constexpr double kStepBandMinHz = 1.0;
constexpr double kStepBandMaxHz = 3.5;

SubModel identify_sub_model(SubModelId id,
                            const std::vector<Experiment>& experiments,
                            const LearnOptions& options,
                            double frame_time_s) {
  const std::size_t k = static_cast<std::size_t>(id);
  IdentifyOptions o;
  o.order = options.orders[k];
  o.block_rows = options.block_rows[k];
  o.remove_operating_point = true;
  if (id != SubModelId::kPreprocessing)
    o.stability_margin = 1.0 - std::exp(-frame_time_s / options.state_memory_s);
  const Eigen::Index s = o.block_rows > 0 ? o.block_rows : block_rows_default(experiments, o.order);
  for (std::size_t j = 0; j < experiments.size(); ++j)
    if (experiments[j].samples() < 2 * s)
      throw std::invalid_argument(
          std::string("learn: ") + to_string(id) + ": capture " + std::to_string(j) + " has " +
          std::to_string(experiments[j].samples()) + " frames, expected at least 2 s = " +
          std::to_string(2 * s) + " (s = " + std::to_string(s) +
          " block rows) (hint: lower --orders or --block-rows, or leave the short capture out)");
  IdentifyResult r;
  try {
    r = identify(experiments, o);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("learn: ") + to_string(id) + ": " + e.what());
  }
  SubModel m;
  m.model = std::move(r.model);
  m.operating_point = std::move(r.operating_point);
  m.x0 = std::move(r.x0);
  m.singular_values = std::move(r.singular_values);
  m.block_rows = r.block_rows;
  m.status = to_string(r.status);
  m.message = r.message;
  return m;
}

// What an identification costs, to split them between ranks: N r^2 for r = 2 s (m + p) rows, the
// cost of the R factor (the stream QR's 2 N r^2; gram's N (m + p) r grows the same way in s).
// Measured on six procedural walks of 4e3 frames (docs/scale.md), the R factor took 35-87 % of
// each sub-model's time and B/D most of the rest, by data-dependent paths no size predicts.
double identify_cost(SubModelId id,
                     const std::vector<Experiment>& experiments,
                     const LearnOptions& options) {
  const std::size_t k = static_cast<std::size_t>(id);
  const Eigen::Index s = options.block_rows[k] > 0
                             ? options.block_rows[k]
                             : block_rows_default(experiments, options.orders[k]);
  double samples = 0;
  for (const Experiment& e : experiments) samples += static_cast<double>(e.samples());
  const auto r =
      static_cast<double>(2 * s * (experiments.front().u.rows() + experiments.front().y.rows()));
  return samples * r * r;
}

}  // namespace

void check_same_layout(const Skeleton& first,
                       const std::string& first_name,
                       const Skeleton& s,
                       const std::string& who) {
  const std::string hint = "every capture must use one skeleton (" + first_name + "'s)";
  if (s.size() != first.size())
    throw std::invalid_argument(who + ": expected " + std::to_string(first.size()) +
                                " joints (as " + first_name + "), got " + std::to_string(s.size()) +
                                " (hint: " + hint + ")");
  for (int j = 0; j < s.size(); ++j) {
    const Joint& a = first.joint(j);
    const Joint& b = s.joint(j);
    if (a.name != b.name || a.parent != b.parent || a.channels != b.channels)
      throw std::invalid_argument(who + ": joint " + std::to_string(j) + ": expected '" + a.name +
                                  "' with the parent and channels of " + first_name + ", got '" +
                                  b.name + "'" +
                                  (a.name == b.name ? " with another parent or channel list" : "") +
                                  " (hint: " + hint + ")");
  }
}

double mean_horizontal_speed(const Eigen::Matrix3Xd& smooth, double frame_time_s) {
  if (smooth.cols() < 2) return 0;
  double length = 0;
  for (Eigen::Index t = 1; t < smooth.cols(); ++t)
    length += std::hypot(smooth(0, t) - smooth(0, t - 1), smooth(2, t) - smooth(2, t - 1));
  return length / (frame_time_s * static_cast<double>(smooth.cols() - 1));
}

GaitSignals model_signals(const LocomotionModel& model, const Capture& capture, Motion* resampled) {
  check_same_layout(model.skeleton, "the model", capture.skeleton, capture.name);
  Motion motion = capture.motion;
  if (std::abs(motion.frame_time_s - model.frame_time_s) > kFrameTimeToleranceS)
    motion = resample(capture.skeleton, motion, model.frame_time_s);
  ExpMapReference reference;
  reference.pelvis = model.sub(SubModelId::kPs).operating_point.y_mean;
  for (std::size_t c = 0; c < 5; ++c)
    reference.chains[c] =
        model.models[static_cast<std::size_t>(SubModelId::kS1) + c].operating_point.y_mean;
  GaitSignals g = extract_gait_signals(capture.skeleton,
                                       model.chains,
                                       motion,
                                       model.meters_per_unit,
                                       model.cutoff_hz,
                                       capture.name,
                                       &reference);
  if (resampled != nullptr) *resampled = std::move(motion);
  return g;
}

std::array<Experiment, kSubModelCount> sub_model_experiments(const GaitSignals& g,
                                                             int lower_neck,
                                                             double frame_time_s) {
  const Eigen::Index N = g.pelvis_position.cols();
  const Eigen::MatrixXd& spine = g.chains[static_cast<std::size_t>(Chain::kSpine)];
  const Eigen::MatrixXd neck = spine.middleRows(3 * lower_neck, 3);
  return {Experiment{Eigen::MatrixXd(0, N), g.path.zigzag_local},
          Experiment{pelvis_motion_inputs(g.pelvis_position, g.path.heading_rad, frame_time_s),
                     g.pelvis_rotation},
          Experiment{g.pelvis_rotation, g.chains[0]},
          Experiment{g.pelvis_rotation, g.chains[1]},
          Experiment{g.pelvis_rotation, spine},
          Experiment{neck, g.chains[3]},
          Experiment{neck, g.chains[4]}};
}

LocomotionModel learn_locomotion(const std::vector<Capture>& input, const LearnOptions& options) {
  SerialCommunicator one;
  return learn_locomotion(input, options, one);
}

LocomotionModel learn_locomotion(const std::vector<Capture>& input,
                                 const LearnOptions& options,
                                 Communicator& comm) {
  if (input.empty()) throw std::invalid_argument("learn: expected at least one capture, got none");
  if (!(options.state_memory_s > 0 && std::isfinite(options.state_memory_s)))
    throw std::invalid_argument("learn: expected a state memory > 0 s, got " +
                                std::to_string(options.state_memory_s));
  if (!(options.frame_time_s >= 0 && std::isfinite(options.frame_time_s)))
    throw std::invalid_argument("learn: expected a frame time >= 0, got " +
                                std::to_string(options.frame_time_s));
  std::vector<Capture> captures = input;
  for (Capture& c : captures) {
    check_same_layout(
        captures.front().skeleton, captures.front().name, c.skeleton, "learn: " + c.name);
    // A capture already at the rate up to the BVH's printed precision (a 30 fps file says
    // 0.0333333) is kept as it is: resampling it by 3e-8 s per frame would change nothing but
    // the rounding, which learning amplifies (docs/locomotion.md, "Frame rate").
    if (options.frame_time_s > 0 &&
        std::abs(c.motion.frame_time_s - options.frame_time_s) > kFrameTimeToleranceS)
      c.motion = resample(c.skeleton, c.motion, options.frame_time_s);
    if (std::abs(c.motion.frame_time_s - captures.front().motion.frame_time_s) >
        kFrameTimeToleranceS)
      throw std::invalid_argument(
          "learn: " + c.name + ": expected the frame time of " + captures.front().name + " (" +
          std::to_string(captures.front().motion.frame_time_s) + " s), got " +
          std::to_string(c.motion.frame_time_s) + " s (hint: resample all with --fps)");
  }
  LocomotionModel model;
  const Capture& first = captures.front();
  model.skeleton = first.skeleton;
  model.chains = assign_chains(first.skeleton, &first.motion);
  check_drivable(model.skeleton, model.chains, "learn: " + first.name);
  model.lower_neck = lower_neck_position(model.skeleton, model.chains);
  const UnitsEstimate units = estimate_units(first.skeleton, first.motion, model.chains);
  model.meters_per_unit = units.meters_per_unit;
  model.unit = units.unit;
  model.frame_time_s = first.motion.frame_time_s;

  // Step frequency from the pelvis bob (the vertical oscillation is at the step frequency).
  std::vector<Eigen::VectorXd> heights;
  for (const Capture& c : captures) {
    Eigen::VectorXd h(c.motion.frames());
    for (int t = 0; t < c.motion.frames(); ++t)
      h(t) = forward_kinematics(c.skeleton, c.motion, t)
                 .world_p[static_cast<std::size_t>(model.chains.pelvis)]
                 .y();
    if (h.size() < 4)
      throw std::invalid_argument("learn: " + c.name + ": expected a walk of many frames, got " +
                                  std::to_string(h.size()));
    heights.push_back(std::move(h));
  }
  const double max_hz = std::min(kStepBandMaxHz, 0.45 / model.frame_time_s);
  model.step_frequency_hz =
      dominant_frequency_hz(heights, model.frame_time_s, kStepBandMinHz, max_hz);
  model.cutoff_hz = kCutoffPerStepFrequency * model.step_frequency_hz;

  std::array<std::vector<Experiment>, kSubModelCount> experiments;
  model.template_frame = Eigen::VectorXd::Zero(model.skeleton.channel_count());
  ExpMapReference reference;
  std::vector<Eigen::VectorXd> headings;  // per capture, for the turn response
  double frames = 0, height_sum = 0, speed_sum = 0;
  for (const Capture& c : captures) {
    // The first capture's first frame picks every joint's exp-map branch for all of them.
    const GaitSignals g = extract_gait_signals(c.skeleton,
                                               model.chains,
                                               c.motion,
                                               model.meters_per_unit,
                                               model.cutoff_hz,
                                               "learn: " + c.name,
                                               model.trials.empty() ? nullptr : &reference);
    if (model.trials.empty()) {
      reference.pelvis = g.pelvis_rotation.col(0);
      for (std::size_t k = 0; k < 5; ++k) reference.chains[k] = g.chains[k].col(0);
    }
    const Eigen::Index N = c.motion.frames();
    headings.push_back(g.path.heading_rad);
    std::array<Experiment, kSubModelCount> e =
        sub_model_experiments(g, model.lower_neck, model.frame_time_s);
    for (std::size_t k = 0; k < kSubModelCount; ++k) experiments[k].push_back(std::move(e[k]));
    TrainingTrial trial;
    trial.name = c.name;
    trial.speed_m_s = mean_horizontal_speed(g.path.smooth, model.frame_time_s);
    trial.zigzag_local = g.path.zigzag_local;
    trial.pelvis_rotation = g.pelvis_rotation;
    trial.chains = g.chains;
    model.trials.push_back(std::move(trial));
    model.template_frame += c.motion.values.colwise().sum().transpose();
    frames += static_cast<double>(N);
    height_sum += g.path.smooth.row(1).sum();
    speed_sum += model.trials.back().speed_m_s;
  }
  model.template_frame /= frames;
  model.pelvis_height_m = height_sum / frames;
  model.mean_speed_m_s = speed_sum / static_cast<double>(captures.size());
  // The sub-models of one step are independent identifications: split between the ranks by
  // their cost, each identified by one rank and shared with all (every rank then holds the
  // one-process model: the same sums in the same order).
  const auto identify_ids = [&](std::initializer_list<SubModelId> ids) {
    std::vector<double> costs;
    for (const SubModelId id : ids)
      costs.push_back(identify_cost(id, experiments[static_cast<std::size_t>(id)], options));
    const std::vector<int> owners = balanced_owners(costs, comm.size());
    std::vector<SubModelOutcome> outcomes(costs.size());
    std::size_t i = 0;
    for (const SubModelId id : ids) {
      const auto k = static_cast<std::size_t>(id);
      if (owners[i] == comm.rank()) try {
          outcomes[i].model = identify_sub_model(id, experiments[k], options, model.frame_time_s);
        } catch (const std::invalid_argument& e) {
          outcomes[i].error = e.what();
        }
      ++i;
    }
    i = 0;
    for (const SubModelId id : ids) {
      model.models[static_cast<std::size_t>(id)] = share_sub_model(comm, owners[i], outcomes[i]);
      ++i;
    }
  };
  // Replaces the input of `targets` in every trial by `source`'s simulated output (rows
  // first_row .. first_row + 2).
  const auto feed =
      [&](SubModelId source, Eigen::Index first_row, std::initializer_list<SubModelId> targets) {
        const auto k = static_cast<std::size_t>(source);
        for (std::size_t j = 0; j < captures.size(); ++j) {
          const Eigen::MatrixXd y =
              simulate_sub_model(model.models[k], experiments[k][j].u, model.models[k].x0[j]);
          for (SubModelId t : targets)
            experiments[static_cast<std::size_t>(t)][j].u = y.middleRows(first_row, 3);
        }
      };
  identify_ids({SubModelId::kPreprocessing, SubModelId::kPs});
  // The turn response on what PS leaves unexplained in each trial (from its identified x0).
  std::vector<Eigen::MatrixXd> residuals, turns;
  for (std::size_t j = 0; j < captures.size(); ++j) {
    const Experiment& e = experiments[static_cast<std::size_t>(SubModelId::kPs)][j];
    const SubModel& ps = model.sub(SubModelId::kPs);
    residuals.push_back(e.y - simulate_sub_model(ps, e.u, ps.x0[j]));
    turns.push_back(turn_inputs(e.u, headings[j], model.frame_time_s));
  }
  model.turn_input_limit = turn_input_limit(turns);
  // Fitted on the slow parts: a turn lasts seconds, and what PS leaves at the gait frequencies is
  // its error on the gait, which no turn input explains (it only dilutes the share of the
  // residual a turn row explains, kTurnMinExplained).
  for (std::size_t j = 0; j < captures.size(); ++j) {
    residuals[j] = zero_phase_lowpass(residuals[j], model.cutoff_hz, model.frame_time_s);
    turns[j] = zero_phase_lowpass(turns[j], model.cutoff_hz, model.frame_time_s);
  }
  model.turn_gain = fit_turn_gain(residuals, turns);
  // S1..S3 are trained on PS's output without the turn response: trained with it, the Bandai
  // model walked the 0.8 m/s line with its stance toes at 22.5 cm/s against 13.9, and the 180 deg
  // arc at 22.4 against 12.1 (synthesis/bandai), for turns about the same (pelvis 1.8 deg into
  // the 90 deg arc either way, lean 1.8 against 1.4 deg).
  if (options.cascade_training)
    feed(SubModelId::kPs, 0, {SubModelId::kS1, SubModelId::kS2, SubModelId::kS3});
  identify_ids({SubModelId::kS1, SubModelId::kS2, SubModelId::kS3});
  if (options.cascade_training)
    feed(SubModelId::kS3, 3 * model.lower_neck, {SubModelId::kS4, SubModelId::kS5});
  identify_ids({SubModelId::kS4, SubModelId::kS5});
  validate_locomotion_model(model);
  return model;
}

}  // namespace locoid
