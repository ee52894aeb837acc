#include "reference/locomotion/cascade.hpp"

#include <stdexcept>
#include <string>

#include "reference/locomotion/turn_response.hpp"

namespace locoid {
namespace {

// The output signal of `link` in a capture's signals.
const Eigen::MatrixXd output_signal(const GaitSignals& g, const CascadeLink& link) {
  switch (link.output) {
    case CascadeOutput::kZigzag:
      return g.path.zigzag_local;
    case CascadeOutput::kPelvisRotation:
      return g.pelvis_rotation;
    case CascadeOutput::kChain:
      break;
  }
  return g.chains[link.chain];
}

// Every sub-model driven by `input`, run on `u` into its chain of the walk.
void run_links(const LocomotionModel& model,
               CascadeInput input,
               const Eigen::MatrixXd& u,
               const InitialStates& x0,
               Walk& walk) {
  for (const CascadeLink& link : kCascade)
    if (link.input == input && link.output == CascadeOutput::kChain)
      walk.chains[link.chain] =
          simulate_sub_model(model.sub(link.id), u, x0.x0[static_cast<std::size_t>(link.id)]);
}

}  // namespace

void check_initial_states(const LocomotionModel& model, const InitialStates& x0) {
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    if (x0.x0[k].size() != model.models[k].model.states())
      throw std::invalid_argument(std::string("walk: initial state of ") +
                                  to_string(static_cast<SubModelId>(k)) + ": expected " +
                                  std::to_string(model.models[k].model.states()) +
                                  " entries, got " + std::to_string(x0.x0[k].size()));
}

std::pair<Eigen::Index, Eigen::Index> cascade_sizes(const ChainAssignment& chains, SubModelId id) {
  const CascadeLink& link = cascade_link(id);
  const Eigen::Index inputs = link.input == CascadeInput::kNone           ? 0
                              : link.input == CascadeInput::kPelvisMotion ? kPelvisMotionInputs
                                                                          : 3;
  const Eigen::Index outputs = link.output == CascadeOutput::kChain
                                   ? 3 * static_cast<Eigen::Index>(chains.chain(link.chain).size())
                                   : 3;
  return {inputs, outputs};
}

Eigen::MatrixXd simulate_sub_model(const SubModel& s,
                                   const Eigen::Ref<const Eigen::MatrixXd>& u,
                                   const Eigen::VectorXd& x0) {
  const Eigen::MatrixXd centred = u.colwise() - s.operating_point.u_mean;
  Eigen::MatrixXd y = simulate(s.model, centred, x0);
  y.colwise() += s.operating_point.y_mean;
  return y;
}

Eigen::Index input_first_row(CascadeInput input, int lower_neck) {
  return input == CascadeInput::kLowerNeck ? 3 * static_cast<Eigen::Index>(lower_neck) : 0;
}

std::array<Experiment, kSubModelCount> sub_model_experiments(const GaitSignals& g,
                                                             int lower_neck,
                                                             double frame_time_s) {
  const Eigen::Index N = g.pelvis_position.cols();
  std::array<Experiment, kSubModelCount> out;
  for (const CascadeLink& link : kCascade) {
    Experiment& e = out[static_cast<std::size_t>(link.id)];
    switch (link.input) {
      case CascadeInput::kNone:
        e.u = Eigen::MatrixXd(0, N);
        break;
      case CascadeInput::kPelvisMotion:
        e.u = pelvis_motion_inputs(g.pelvis_position, g.path.heading_rad, frame_time_s);
        break;
      case CascadeInput::kPelvisRotation:
        e.u = g.pelvis_rotation;
        break;
      case CascadeInput::kLowerNeck:
        e.u = output_signal(g, cascade_link(input_source(link.input)))
                  .middleRows(input_first_row(link.input, lower_neck), 3);
        break;
    }
    e.y = output_signal(g, link);
  }
  return out;
}

Walk run_cascade(const LocomotionModel& model,
                 const PelvisTrajectory& trajectory,
                 const InitialStates& x0) {
  check_initial_states(model, x0);
  check_trajectory(trajectory, "walk");
  Walk w;
  w.pelvis_position = trajectory.position;
  w.heading_rad = trajectory.heading_rad;
  const Eigen::MatrixXd ps_inputs =
      pelvis_motion_inputs(trajectory.position, trajectory.heading_rad, model.frame_time_s);
  const SubModelId ps = input_source(CascadeInput::kPelvisRotation);
  const Eigen::MatrixXd ps_rotation =
      simulate_sub_model(model.sub(ps), ps_inputs, x0.x0[static_cast<std::size_t>(ps)]);
  // S1..S3 are driven by PS alone, as they were trained (learn.cpp); the turn response turns the
  // pelvis, and the trunk with it, while the hips take it back (turn_hips_back).
  run_links(model, CascadeInput::kPelvisRotation, ps_rotation, x0, w);
  w.pelvis_rotation = ps_rotation;
  if (!model.turn_gain.isZero()) {
    w.pelvis_rotation += clamp_turn_response(
        model.turn_gain *
            clamp_turn_inputs(turn_inputs(ps_inputs, trajectory.heading_rad, model.frame_time_s),
                              model.turn_input_limit),
        model.turn_response_limit);
    turn_hips_back(model, ps_rotation, w.pelvis_rotation, w.chains);
  }
  const Eigen::MatrixXd neck =
      w.chains[cascade_link(input_source(CascadeInput::kLowerNeck)).chain].middleRows(
          input_first_row(CascadeInput::kLowerNeck, model.lower_neck), 3);
  run_links(model, CascadeInput::kLowerNeck, neck, x0, w);
  return w;
}

Walk drop_start(const Walk& w, Eigen::Index k) {
  const Eigen::Index N = w.frames() - k;
  Walk out;
  out.pelvis_position = w.pelvis_position.rightCols(N);
  out.heading_rad = w.heading_rad.tail(N);
  out.pelvis_rotation = w.pelvis_rotation.rightCols(N);
  for (Chain c : kAllChains) out.chains[c] = w.chains[c].rightCols(N);
  return out;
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
