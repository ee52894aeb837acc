/// @file
/// Exact small quadratic programs for constraint generation (docs/stability.md, "cg"): each of
/// its QPs is a least-distance problem, min ||x|| over a polyhedron, solved to rounding by
/// Lawson and Hanson's active-set algorithms (Solving Least Squares Problems, 1974, ch. 23:
/// NNLS, and LDP by NNLS). Why not the SDP solver: CSDP meets its tolerances only, and where it
/// stopped short (its codes 4-7) the cut QP's answer was a point far from the minimizer, so the
/// cuts that followed and the model depended on where it stopped. Debian 12 packages no C or C++
/// QP solver (only R's quadprog and nnls).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace locoid::detail {

struct NonNegativeLeastSquares {
  Eigen::VectorXd u;   ///< argmin ||E u - f|| subject to u >= 0
  int iterations = 0;  ///< active-set changes
  bool converged = false;
};

/// Lawson-Hanson NNLS (ch. 23, algorithm NNLS) for E of m x c. Stops after 3c outer iterations
/// (the algorithm ends in finitely many; the cap guards rounding cycles), converged = false then.
NonNegativeLeastSquares nonnegative_least_squares(const Eigen::MatrixXd& E,
                                                  const Eigen::VectorXd& f);

struct LeastDistance {
  Eigen::VectorXd x;  ///< argmin ||x|| subject to G x >= h
  int iterations = 0;
};

/// min ||x||_2 subject to G x >= h (G: c x d), by NNLS on E = [G^T; h^T], f = [0; 1] (ch. 23,
/// algorithm LDP): with u the NNLS solution and r = E u - f, x = -r(0:d) / r(d). Empty when the
/// constraints are incompatible (r = 0) or NNLS did not converge.
std::optional<LeastDistance> least_distance(const Eigen::MatrixXd& G, const Eigen::VectorXd& h);

}  // namespace locoid::detail
