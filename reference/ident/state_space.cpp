#include "reference/ident/state_space.hpp"

#include <stdexcept>
#include <string>

#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/experiment_checks.hpp"

namespace locoid {
namespace {

void expect_shape(const std::string& who,
                  const char* name,
                  const Eigen::MatrixXd& M,
                  Eigen::Index rows,
                  Eigen::Index cols) {
  check_shape(who, name, M, rows, cols, "A is n x n, B n x m, C p x n, D p x m");
  if (!M.allFinite()) throw std::invalid_argument(who + ": " + name + " contains NaN or Inf");
}

}  // namespace

void validate_model(const StateSpaceModel& model, const std::string& who) {
  const Eigen::Index n = model.A.rows(), m = model.B.cols(), p = model.C.rows();
  expect_shape(who, "A", model.A, n, n);
  expect_shape(who, "B", model.B, n, m);
  expect_shape(who, "C", model.C, p, n);
  expect_shape(who, "D", model.D, p, m);
}

Eigen::MatrixXd simulate(const StateSpaceModel& model,
                         const Eigen::Ref<const Eigen::MatrixXd>& u,
                         const Eigen::Ref<const Eigen::VectorXd>& x0) {
  if (u.rows() != model.inputs())
    throw std::invalid_argument("simulate: expected " + std::to_string(model.inputs()) +
                                " input rows, got " + std::to_string(u.rows()) +
                                " (hint: u is m x N)");
  if (x0.size() != model.states())
    throw std::invalid_argument("simulate: expected x0 of size " + std::to_string(model.states()) +
                                ", got " + std::to_string(x0.size()));
  Eigen::VectorXd x = x0;
  return simulate_continue(model, u, x);
}

Eigen::MatrixXd simulate_continue(const StateSpaceModel& model,
                                  const Eigen::Ref<const Eigen::MatrixXd>& u,
                                  Eigen::VectorXd& x) {
  if (u.rows() != model.inputs() || x.size() != model.states())
    throw std::invalid_argument(
        "simulate_continue: expected u with " + std::to_string(model.inputs()) +
        " rows and a state of size " + std::to_string(model.states()) + ", got " +
        std::to_string(u.rows()) + " rows and " + std::to_string(x.size()) + " (hint: u is m x N)");
  Eigen::MatrixXd y(model.outputs(), u.cols());
  Eigen::VectorXd next(model.states());
  for (Eigen::Index t = 0; t < u.cols(); ++t) {
    y.col(t).noalias() = model.C * x;
    y.col(t).noalias() += model.D * u.col(t);
    next.noalias() = model.A * x;
    next.noalias() += model.B * u.col(t);
    x.swap(next);
  }
  return y;
}

Eigen::MatrixXd simulate_free(const StateSpaceModel& model,
                              const Eigen::Ref<const Eigen::VectorXd>& x0,
                              Eigen::Index samples) {
  return simulate(model, Eigen::MatrixXd::Zero(model.inputs(), samples), x0);
}

Eigen::MatrixXd markov_parameters(const StateSpaceModel& model, Eigen::Index count) {
  const Eigen::Index p = model.outputs(), m = model.inputs();
  Eigen::MatrixXd h(count * p, m);
  if (count == 0) return h;
  h.topRows(p) = model.D;
  Eigen::MatrixXd AkB = model.B;  // A^{k-1} B
  for (Eigen::Index k = 1; k < count; ++k) {
    h.middleRows(k * p, p).noalias() = model.C * AkB;
    AkB = model.A * AkB;
  }
  return h;
}

Eigen::MatrixXd observability_matrix(const StateSpaceModel& model, Eigen::Index blocks) {
  const Eigen::Index p = model.outputs();
  Eigen::MatrixXd O(blocks * p, model.states());
  // An order-0 model has no columns and Eigen no storage: a block at a row offset would add that
  // offset to a null pointer (UB clang's -fsanitize=pointer-overflow reports).
  if (blocks == 0 || model.states() == 0) return O;
  O.topRows(p) = model.C;
  for (Eigen::Index k = 1; k < blocks; ++k)
    O.middleRows(k * p, p).noalias() = O.middleRows((k - 1) * p, p) * model.A;
  return O;
}

double spectral_radius(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  if (A.rows() == 0) return 0.0;
  return eigenvalues(A).cwiseAbs().maxCoeff();
}

}  // namespace locoid
