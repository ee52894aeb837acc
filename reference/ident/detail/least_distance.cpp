#include "reference/ident/detail/least_distance.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <vector>

namespace locoid::detail {
namespace {

// The least-squares solution on the columns `passive` of E, zero elsewhere.
Eigen::VectorXd solve_on(const Eigen::MatrixXd& E,
                         const Eigen::VectorXd& f,
                         const std::vector<Eigen::Index>& passive) {
  Eigen::MatrixXd columns(E.rows(), static_cast<Eigen::Index>(passive.size()));
  for (std::size_t k = 0; k < passive.size(); ++k)
    columns.col(static_cast<Eigen::Index>(k)) = E.col(passive[k]);
  const Eigen::VectorXd z_passive = columns.colPivHouseholderQr().solve(f);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(E.cols());
  for (std::size_t k = 0; k < passive.size(); ++k)
    z(passive[k]) = z_passive(static_cast<Eigen::Index>(k));
  return z;
}

}  // namespace

NonNegativeLeastSquares nonnegative_least_squares(const Eigen::MatrixXd& E,
                                                  const Eigen::VectorXd& f) {
  const Eigen::Index c = E.cols();
  NonNegativeLeastSquares out;
  out.u = Eigen::VectorXd::Zero(c);
  // A dual value below this is zero: the gradient E^T r is a sum of products of E's entries
  // with the residual's, each exact to a few ulps of ||E|| ||f||.
  const double tol =
      10 * std::numeric_limits<double>::epsilon() * E.norm() * f.norm() * static_cast<double>(c);
  std::vector<bool> in_passive(static_cast<std::size_t>(c), false);
  // Coefficients whose own least squares came out <= 0 when they joined: excluded until the next
  // step, since in exact arithmetic w_t > 0 makes z_t > 0 and only rounding (a column nearly
  // dependent on the passive ones) breaks it; retrying them would cycle.
  std::vector<bool> excluded(static_cast<std::size_t>(c), false);
  std::vector<Eigen::Index> passive;
  for (int outer = 0; outer < 3 * c + 1; ++outer) {
    const Eigen::VectorXd w = E.transpose() * (f - E * out.u);
    Eigen::Index t = -1;
    for (Eigen::Index j = 0; j < c; ++j)
      if (!in_passive[static_cast<std::size_t>(j)] && !excluded[static_cast<std::size_t>(j)] &&
          w(j) > tol && (t < 0 || w(j) > w(t)))
        t = j;
    if (t < 0) {
      out.converged = true;
      return out;
    }
    passive.push_back(t);
    Eigen::VectorXd z = solve_on(E, f, passive);
    if (!(z(t) > 0)) {
      passive.pop_back();
      excluded[static_cast<std::size_t>(t)] = true;
      continue;
    }
    std::fill(excluded.begin(), excluded.end(), false);
    in_passive[static_cast<std::size_t>(t)] = true;
    ++out.iterations;
    // Inner loop: step from u toward the passive set's least-squares solution until every
    // passive coefficient is positive, dropping those that reach zero on the way.
    for (int inner = 0; inner <= c; ++inner) {
      if (inner > 0) z = solve_on(E, f, passive);
      double alpha = 1;
      Eigen::Index blocking = -1;  // the passive coefficient the step brings to zero
      for (Eigen::Index j : passive)
        if (z(j) <= 0) {
          const double step = out.u(j) / (out.u(j) - z(j));
          if (blocking < 0 || step < alpha) {
            alpha = step;
            blocking = j;
          }
        }
      if (blocking < 0) {
        out.u = z;
        break;
      }
      out.u += alpha * (z - out.u);
      std::vector<Eigen::Index> kept;
      for (Eigen::Index j : passive)
        if (j != blocking && out.u(j) > 0) {
          kept.push_back(j);
        } else {
          out.u(j) = 0;
          in_passive[static_cast<std::size_t>(j)] = false;
          ++out.iterations;
        }
      passive = std::move(kept);
    }
  }
  return out;  // not converged within the cap
}

std::optional<LeastDistance> least_distance(const Eigen::MatrixXd& G, const Eigen::VectorXd& h) {
  const Eigen::Index d = G.cols();
  Eigen::MatrixXd E(d + 1, G.rows());
  E.topRows(d) = G.transpose();
  E.row(d) = h.transpose();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(d + 1);
  f(d) = 1;
  const NonNegativeLeastSquares nnls = nonnegative_least_squares(E, f);
  if (!nnls.converged) return std::nullopt;
  const Eigen::VectorXd r = E * nnls.u - f;
  // r(d) = h^T u - 1 < 0 whenever the constraints are compatible (L&H ch. 23, theorem 23.4);
  // r = 0 says they are not. Within 1e-12 of 0 (f has norm 1) is 0 to rounding: the answer's
  // norm ||r(0:d)|| / |r(d)| would be rounding blown up 1e12 times.
  if (!(r(d) < -1e-12)) return std::nullopt;
  return LeastDistance{-r.head(d) / r(d), nnls.iterations};
}

}  // namespace locoid::detail
