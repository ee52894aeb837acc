/// @file
/// Initial-state estimation for a known (A, B, C, D) (Suleiman et al., section III-C).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid {

struct InitialState {
  Eigen::VectorXd x0;
  double condition = 0;  ///< of the observability regressor used
};

/// x0 from the first s samples, the paper's eq. (16): [y_1..y_s] = O_s x0 + T_s [u_1..u_s], solved
/// with the pseudo-inverse of O_s. Precondition: experiment.samples() >= s, s p >= n.
InitialState initial_state_eq16(const StateSpaceModel& model,
                                const Experiment& experiment,
                                Eigen::Index s);
/// The same for experiment `experiment` of `source` (only its first s samples are read).
InitialState initial_state_eq16(const StateSpaceModel& model,
                                const SampleSource& source,
                                std::size_t experiment,
                                Eigen::Index s);

/// x0 by least squares over the whole record: argmin sum_t ||y_t - C A^t x0 - (forced
/// response)_t||^2.
InitialState initial_state_least_squares(const StateSpaceModel& model,
                                         const Experiment& experiment);
/// The same for experiment `experiment` of `source`, read chunk_samples at a time.
InitialState initial_state_least_squares(const StateSpaceModel& model,
                                         const SampleSource& source,
                                         std::size_t experiment,
                                         Eigen::Index chunk_samples);

/// Every experiment's x0 on rank 0 when each rank computed those of its `owned` experiments
/// (owned_experiments): x0 and conditions hold one entry per experiment, set for the owned ones
/// (x0[j] an n-vector). Returns the largest condition number, over all experiments on rank 0 and
/// over the owned ones elsewhere. Sends n + 1 doubles per experiment.
double gather_initial_states(Communicator& comm,
                             const std::vector<std::size_t>& owned,
                             Eigen::Index n,
                             std::vector<Eigen::VectorXd>& x0,
                             const std::vector<double>& conditions);

}  // namespace locoid
