/// @file
/// Learning the locomotion model from motion captures (Suleiman et al., section IV;
/// ../shared/DESIGN.md 2.6), as a sequence of named stages (docs/locomotion.md, "Pipeline"):
///
///     captures -> at the model's frame time, one layout (capture.hpp)
///       -> the model's frame: skeleton, chains, units
///       -> pelvis posed once (prepare), gait rates: step frequency and cutoff
///       -> training set: signals per capture (gait_signals.hpp) as the experiments of the
///          cascade table (cascade.hpp), trials for the baselines, template frame, means
///       -> for each cascade step: its inputs fed from the previous step's simulated outputs
///          (cascade training), its sub-models identified (sub_model_identification.hpp); after
///          PS, the turn response (turn_response.hpp)
///       -> the training floor (contacts.hpp), validation
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/locomotion/capture.hpp"
#include "reference/locomotion/locomotion_model.hpp"
#include "reference/locomotion/tuning.hpp"

namespace locoid {

struct LearnOptions {
  /// preprocessing, PS, S1..S5 (the paper's orders by default).
  std::array<Eigen::Index, kSubModelCount> orders = kPaperOrders;
  /// Block rows s per sub-model; 0 takes identify's default (s = 2n).
  std::array<Eigen::Index, kSubModelCount> block_rows = {0, 0, 0, 0, 0, 0, 0};
  /// Resample every capture to this frame time first (0 keeps the captures' own, which must
  /// then agree).
  double frame_time_s = kModelFrameTimeS;
  /// Train S1..S3 on PS's simulated pelvis rotation and S4, S5 on S3's simulated lower neck
  /// (each from its trial's identified x0) instead of the captured ones: the inputs the cascade
  /// gives them in synthesis. Why: the captured pelvis rotations of a gait fill only a thin
  /// periodic subset of R^3, the chain models' gain off it is unconstrained, and PS's small
  /// errors land there (procedural trials: 1.1 degrees of pelvis error became 30 degrees in the
  /// legs). false gives the paper's training on the captured signals.
  bool cascade_training = true;
  /// Every tuning value (tuning.hpp); recorded in the model.
  LocomotionTuning tuning;
};

/// Learns the model by the stages above. Every capture must have the first capture's skeleton
/// layout (joint names, parents, channels) and, after resampling, its frame time; the chains and
/// the length unit come from the first capture (assign_chains, estimate_units) and
/// check_drivable must pass; the step frequency is the dominant frequency of all pelvis heights
/// in the tuning's band. Throws std::invalid_argument (naming the capture) for no captures,
/// mismatched layouts or frame times, a skeleton that cannot be driven, a capture that does not
/// walk, captures too short for the block rows, or invalid options or tuning.
LocomotionModel learn_locomotion(const std::vector<Capture>& captures, const LearnOptions& options);

/// The same on the ranks of `comm` (`mpirun -np P locoid learn`, docs/scale.md): every rank
/// gets the same captures, the sub-models of each step of the cascade are split between the
/// ranks by their cost, and every rank returns the model one process makes (each sub-model
/// identified by one rank as one process would, then shared). An error of a rank's
/// identification is thrown on every rank.
/// `progress`, when given, is called before each step of the cascade with the sub-models
/// identified so far (of kSubModelCount) and the names of those the step identifies ("ps, s1"),
/// and once at the end with all of them and "".
LocomotionModel learn_locomotion(
    const std::vector<Capture>& captures,
    const LearnOptions& options,
    Communicator& comm,
    const std::function<void(std::size_t identified, const std::string& identifying)>& progress =
        {});

}  // namespace locoid
