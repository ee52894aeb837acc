/// @file
/// One step of the cascade identified (learn's identification stage): each sub-model of the
/// step by multi-dataset PO-MOESP over all captures, its operating point removed and stored,
/// PS and S1..S5 stabilized with the state memory's bound, the step's sub-models split between
/// the ranks of `comm` by cost and shared with all.
#pragma once

#include <array>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// Orders and block rows per sub-model, in SubModelId order.
struct SubModelSizes {
  /// preprocessing, PS, S1..S5: the orders, or with automatic block rows their caps (the
  /// paper's orders by default).
  std::array<Eigen::Index, kSubModelCount> orders = kPaperOrders;
  /// Block rows s per sub-model; 0: from the data (sub_model_size).
  std::array<Eigen::Index, kSubModelCount> block_rows = {0, 0, 0, 0, 0, 0, 0};
};

/// The size sub-model `id` is identified with.
struct SubModelSize {
  Eigen::Index order = 0, block_rows = 0;
  /// The outputs identified: p, or fewer leading principal outputs (principal_outputs.hpp).
  Eigen::Index outputs = 0;
};

/// The part of an output's variance the principal outputs of a chain that is too short for its
/// full output keep at the least: the rest, 1 %, is the size of the captures' own angle noise
/// (a few tenths of a degree of marker jitter on a spine bending 2-5 degrees; CMU 131_01's six
/// spine joints: 8 of 18 components hold 99.4 %, 10 hold 99.98 %).
inline constexpr double kPrincipalVariance = 0.99;

/// The order n, block rows s and outputs sub-model `id` is identified with (docs/locomotion.md,
/// "Model sizes"). Given block rows are used as given, with the given order and every output.
/// Automatic ones follow the data: identify's default s (block_rows_default: 2 n_cap, at most
/// 20) where it fits, else the largest s that does, and n = min(n_cap, s - 1); s fits when every
/// capture has 2s frames and the captures together give the 2s(m + p) Hankel columns the R
/// factor needs. So the paper's orders hold where the data allow them (the Bandai walks: every
/// sub-model at its paper order), and a short set gets smaller models instead of a refusal.
/// Where not even s = 3 (n = 2) fits the full output, the largest s >= 3 at which the principal
/// outputs holding kPrincipalVariance fit, with as many principal outputs as fit there: only a
/// set that would be refused is identified on principal outputs (trading outputs for order
/// wherever the full output fits a small s made larger models on the same few samples, whose
/// arms left their training range on three 2.5 s clips). Throws
/// std::invalid_argument ("learn: <sub-model>: ...", each capture's length in seconds, the
/// minimum, a hint) when neither fits.
SubModelSize sub_model_size(SubModelId id,
                            const std::vector<Experiment>& experiments,
                            const SubModelSizes& sizes,
                            const LocomotionModel& model);

/// Identifies the sub-models of cascade step `step` (kCascade) on experiments[id] (one per
/// capture) into model.models[id], with rho(A) <= exp(-frame time / state_memory_s) for all but
/// the output-only preprocessing model (eq. 20, left as identified). Every rank returns the
/// one-process result; an identification's std::invalid_argument is thrown on every rank
/// ("learn: <sub-model>: ...").
void identify_cascade_step(int step,
                           const std::array<std::vector<Experiment>, kSubModelCount>& experiments,
                           const SubModelSizes& sizes,
                           double state_memory_s,
                           LocomotionModel& model,
                           Communicator& comm);

}  // namespace locoid
