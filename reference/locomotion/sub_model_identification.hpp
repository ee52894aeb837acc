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
  /// preprocessing, PS, S1..S5 (the paper's orders by default).
  std::array<Eigen::Index, kSubModelCount> orders = kPaperOrders;
  /// Block rows s per sub-model; 0 takes identify's default (s = 2n).
  std::array<Eigen::Index, kSubModelCount> block_rows = {0, 0, 0, 0, 0, 0, 0};
};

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
