#include "reference/ident/initial_state.hpp"

#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/detail/output_regressor.hpp"

namespace locoid {
namespace {

// Least squares of the free response C A^t x0 against y minus the forced response.
InitialState fit_free_response(const StateSpaceModel& model, const Experiment& experiment) {
  const Eigen::Index n = model.states();
  detail::QrAccumulator acc(n + 1);
  detail::fold_output_regression(model, experiment, detail::RegressorUnknowns::kX0, acc);
  const detail::LeastSquares ls = detail::solve_triangular_least_squares(
      acc.r().topLeftCorner(n, n), acc.r().topRightCorner(n, 1));
  return {ls.solution.col(0), ls.condition};
}

}  // namespace

InitialState initial_state_eq16(const StateSpaceModel& model,
                                const Experiment& experiment,
                                Eigen::Index s) {
  const Experiment first_samples{experiment.u.leftCols(s), experiment.y.leftCols(s)};
  return fit_free_response(model, first_samples);
}

InitialState initial_state_least_squares(const StateSpaceModel& model,
                                         const Experiment& experiment) {
  return fit_free_response(model, experiment);
}

}  // namespace locoid
