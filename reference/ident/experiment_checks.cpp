#include "reference/ident/experiment_checks.hpp"

#include <stdexcept>

namespace locoid {

void fail_shape(const std::string& who,
                const std::string& what,
                const std::string& expected,
                const std::string& got,
                const std::string& hint) {
  throw std::invalid_argument(who + ": " + what + ": expected " + expected + ", got " + got +
                              (hint.empty() ? std::string() : " (hint: " + hint + ")"));
}

std::string shape_text(Eigen::Index rows, Eigen::Index cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

void check_shape(const std::string& who,
                 const std::string& what,
                 const Eigen::Ref<const Eigen::MatrixXd>& M,
                 Eigen::Index rows,
                 Eigen::Index cols,
                 const std::string& hint) {
  if (M.rows() != rows || M.cols() != cols)
    fail_shape(who, what, shape_text(rows, cols), shape_text(M.rows(), M.cols()), hint);
}

void check_experiments(std::span<const Experiment> experiments,
                       const std::string& who,
                       EmptyInputs empty_inputs) {
  if (experiments.empty())
    throw std::invalid_argument(who + ": no experiments given (hint: pass at least one record)");
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    const Experiment& e = experiments[j];
    const std::string which = "experiment " + std::to_string(j);
    if (e.y.rows() != p)
      fail_shape(who,
                 which,
                 std::to_string(p) + " outputs (as experiment 0)",
                 std::to_string(e.y.rows()),
                 "y is p x N, one column per sample");
    if (e.u.rows() != m)
      fail_shape(who,
                 which,
                 std::to_string(m) + " inputs (as experiment 0)",
                 std::to_string(e.u.rows()),
                 "u is m x N, one column per sample");
    const bool empty_u_allowed = empty_inputs == EmptyInputs::kZeroByNOrEmpty && e.u.size() == 0;
    if (e.u.cols() != e.y.cols() && !(m == 0 && empty_u_allowed))
      fail_shape(who,
                 which,
                 "as many u samples as y samples (" + std::to_string(e.y.cols()) + ")",
                 std::to_string(e.u.cols()),
                 "u and y need one column per sample each");
    if (!e.u.allFinite())
      throw std::invalid_argument(who + ": " + which + ": u contains NaN or Inf");
    if (!e.y.allFinite())
      throw std::invalid_argument(who + ": " + which + ": y contains NaN or Inf");
  }
  if (p < 1) fail_shape(who, "outputs", "at least 1", "0", "p >= 1: y is p x N");
}

}  // namespace locoid
