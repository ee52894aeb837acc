/// @file
/// The cascade (Suleiman et al., section IV, Figs. 3 and 4): which signal feeds each sub-model and
/// which signal it makes, in one table that learning, synthesis, validation and the baselines all
/// read; and the cascade run frame by frame on a pelvis trajectory.
///
///     pelvis trajectory -> PS -> pelvis rotation -> S1 (right leg), S2 (left leg), S3 (spine)
///                                                   S3's lower neck -> S4 (right arm), S5 (left
///                                                   arm)
///     (the preprocessing model makes the zig-zags of an artificial path: zigzag.hpp)
#pragma once

#include <Eigen/Core>
#include <array>

#include "reference/locomotion/gait_signals.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/trajectory.hpp"

namespace locoid {

/// What a sub-model is driven by.
enum class CascadeInput {
  kNone,            ///< output-only (the zig-zag oscillator, eq. 20)
  kPelvisMotion,    ///< pelvis_motion_inputs: velocity in the heading frame and height (4)
  kPelvisRotation,  ///< PS's output (3)
  kLowerNeck,       ///< S3's lower-neck rows (3)
};

/// What a sub-model makes.
enum class CascadeOutput {
  kZigzag,          ///< X_tilde in the heading frame (3)
  kPelvisRotation,  ///< the pelvis exp-map without heading (3)
  kChain,           ///< the exp-maps of one chain's joints (3 per joint)
};

struct CascadeLink {
  SubModelId id;
  CascadeInput input;
  CascadeOutput output;
  Chain chain;  ///< the chain it drives (kChain only)
  int step;     ///< identification step: a step's sub-models depend only on earlier steps
};

inline constexpr int kCascadeSteps = 3;

/// The table, in SubModelId order.
inline constexpr std::array<CascadeLink, kSubModelCount> kCascade = {{
    {SubModelId::kPreprocessing, CascadeInput::kNone, CascadeOutput::kZigzag, Chain::kRightLeg, 0},
    {SubModelId::kPs,
     CascadeInput::kPelvisMotion,
     CascadeOutput::kPelvisRotation,
     Chain::kRightLeg,
     0},
    {SubModelId::kS1, CascadeInput::kPelvisRotation, CascadeOutput::kChain, Chain::kRightLeg, 1},
    {SubModelId::kS2, CascadeInput::kPelvisRotation, CascadeOutput::kChain, Chain::kLeftLeg, 1},
    {SubModelId::kS3, CascadeInput::kPelvisRotation, CascadeOutput::kChain, Chain::kSpine, 1},
    {SubModelId::kS4, CascadeInput::kLowerNeck, CascadeOutput::kChain, Chain::kRightArm, 2},
    {SubModelId::kS5, CascadeInput::kLowerNeck, CascadeOutput::kChain, Chain::kLeftArm, 2},
}};

constexpr const CascadeLink& cascade_link(SubModelId id) {
  return kCascade[static_cast<std::size_t>(id)];
}

/// The sub-model that drives `chain`.
constexpr SubModelId chain_model(Chain chain) {
  for (const CascadeLink& link : kCascade)
    if (link.output == CascadeOutput::kChain && link.chain == chain) return link.id;
  return SubModelId::kPreprocessing;  // unreachable: the table drives every chain
}

/// The sub-model whose output is `input`'s signal (kPelvisRotation: PS; kLowerNeck: the spine's).
constexpr SubModelId input_source(CascadeInput input) {
  return input == CascadeInput::kLowerNeck ? chain_model(Chain::kSpine) : SubModelId::kPs;
}

/// The PS inputs per frame (pelvis_motion_inputs).
inline constexpr Eigen::Index kPelvisMotionInputs = 4;

/// The inputs and outputs of sub-model `id` for the model's skeleton.
std::pair<Eigen::Index, Eigen::Index> cascade_sizes(const ChainAssignment& chains, SubModelId id);

/// One sub-model's response y = G(u - u_mean) + y_mean from x0 (u: m x N; the output-only
/// model takes a 0 x N u).
Eigen::MatrixXd simulate_sub_model(const SubModel& sub_model,
                                   const Eigen::Ref<const Eigen::MatrixXd>& u,
                                   const Eigen::VectorXd& x0);

/// The input and output signals of each sub-model for one capture (its experiment in the
/// multi-dataset identification), in SubModelId order, from the table.
std::array<Experiment, kSubModelCount> sub_model_experiments(const GaitSignals& signals,
                                                             int lower_neck,
                                                             double frame_time_s);

/// The rows of `link`'s input within its source's output (kLowerNeck: the lower neck's three).
Eigen::Index input_first_row(CascadeInput input, int lower_neck);

/// One initial state per sub-model (indexed by SubModelId).
struct InitialStates {
  std::array<Eigen::VectorXd, kSubModelCount> x0;
};

/// Throws std::invalid_argument ("walk: initial state of <sub-model>: expected ...") unless every
/// state has its sub-model's order.
void check_initial_states(const LocomotionModel& model, const InitialStates& x0);

/// A synthesized walk: everything compose_motion needs.
struct Walk {
  Eigen::Matrix3Xd pelvis_position;  ///< X, world metres
  Eigen::VectorXd heading_rad;
  Eigen::Matrix3Xd
      pelvis_rotation;  ///< PS output (plus the turn response): exp-map without heading
  ChainSignals chains;  ///< S1..S5 outputs

  Eigen::Index frames() const { return pelvis_position.cols(); }
};

/// PS and S1..S5 driven by the trajectory from x0, frame 0 first: PS, the turn response
/// (turn_response.hpp) on the pelvis with the hips turned back, S1..S3 on PS's output, S4 and S5
/// on S3's lower neck. Throws std::invalid_argument for states of the wrong size or a trajectory
/// with one heading per position missing.
Walk run_cascade(const LocomotionModel& model,
                 const PelvisTrajectory& trajectory,
                 const InitialStates& x0);

/// The walk without its first k frames (a warm-up).
Walk drop_start(const Walk& walk, Eigen::Index k);

/// The walk as a motion on the model's skeleton (compose_motion with the template frame).
Motion walk_motion(const LocomotionModel& model, const Walk& walk);

}  // namespace locoid
