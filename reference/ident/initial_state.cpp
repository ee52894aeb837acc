#include "reference/ident/initial_state.hpp"

#include <algorithm>

#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/detail/output_regressor.hpp"

namespace locoid {
namespace {

// Least squares of the free response C A^t x0 against y minus the forced response, over the
// whole of one experiment of `source`, read chunk_samples at a time.
InitialState fit_free_response(const StateSpaceModel& model,
                               const SampleSource& source,
                               std::size_t experiment,
                               Eigen::Index chunk_samples) {
  const Eigen::Index n = model.states();
  detail::QrAccumulator acc(n + 1);
  detail::fold_output_regression(
      model, source, experiment, detail::RegressorUnknowns::kX0, acc, chunk_samples);
  const detail::LeastSquares ls = detail::solve_triangular_least_squares(
      acc.r().topLeftCorner(n, n), acc.r().topRightCorner(n, 1));
  return {ls.solution.col(0), ls.condition};
}

}  // namespace

InitialState initial_state_eq16(const StateSpaceModel& model,
                                const Experiment& experiment,
                                Eigen::Index s) {
  const Experiment first_samples{experiment.u.leftCols(s), experiment.y.leftCols(s)};
  return fit_free_response(model, MemorySource({&first_samples, 1}), 0, s);
}

InitialState initial_state_eq16(const StateSpaceModel& model,
                                const SampleSource& source,
                                std::size_t experiment,
                                Eigen::Index s) {
  Experiment first_samples;
  source.read(experiment, 0, s, first_samples);
  return initial_state_eq16(model, first_samples, s);
}

InitialState initial_state_least_squares(const StateSpaceModel& model,
                                         const Experiment& experiment) {
  return fit_free_response(model, MemorySource({&experiment, 1}), 0, kDefaultChunkSamples);
}

InitialState initial_state_least_squares(const StateSpaceModel& model,
                                         const SampleSource& source,
                                         std::size_t experiment,
                                         Eigen::Index chunk_samples) {
  return fit_free_response(model, source, experiment, chunk_samples);
}

double gather_initial_states(Communicator& comm,
                             const std::vector<std::size_t>& owned,
                             Eigen::Index n,
                             std::vector<Eigen::VectorXd>& x0,
                             const std::vector<double>& conditions) {
  // Column j: [x0_j; condition_j], filled by j's owner only, so the sum over ranks gathers them.
  const auto J = static_cast<Eigen::Index>(x0.size());
  Eigen::MatrixXd packed = Eigen::MatrixXd::Zero(n + 1, J);
  for (const std::size_t j : owned) {
    const auto column = static_cast<Eigen::Index>(j);
    packed.col(column).head(n) = x0[j];
    packed(n, column) = conditions[j];
  }
  reduce_sum(comm, packed);
  double worst = 0;
  const auto update = [&](std::size_t j) {
    worst = std::max(worst, packed(n, static_cast<Eigen::Index>(j)));
  };
  if (comm.root()) {
    for (std::size_t j = 0; j < x0.size(); ++j) {
      x0[j] = packed.col(static_cast<Eigen::Index>(j)).head(n);
      update(j);
    }
  } else {
    for (const std::size_t j : owned) update(j);
  }
  return worst;
}

}  // namespace locoid
