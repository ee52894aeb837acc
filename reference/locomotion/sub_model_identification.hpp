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

/// The order n and block rows s sub-model `id` is identified with (docs/locomotion.md, "Model
/// sizes"). Given block rows are used as given, with the given order. Automatic ones follow the
/// data: identify's default s (block_rows_default: 2 n_cap, at most 20) where it fits, else the
/// largest s that does, and n = min(n_cap, s - 1); s fits when every capture has 2s frames and
/// the captures together give the 2s(m + p) Hankel columns the R factor needs. So the paper's
/// orders hold where the data allow them (the Bandai walks: every sub-model at its paper order),
/// and a short set gets smaller models instead of a refusal. Throws std::invalid_argument ("learn:
/// <sub-model>: ...", each capture's length in seconds, the minimum, a hint) when not even s = 3 (n
/// = 2) fits.
std::pair<Eigen::Index, Eigen::Index> sub_model_size(SubModelId id,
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
