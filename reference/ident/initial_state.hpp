/// @file
/// Initial-state estimation for a known (A, B, C, D) (Suleiman et al., section III-C).
#pragma once

#include <Eigen/Core>
#include <cstddef>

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

}  // namespace locoid
