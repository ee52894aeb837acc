/// @file
/// The sums over an experiment's samples from which the output regression's Gram is assembled
/// (output_gram.hpp): with W_t = [A^t | dx_t/dvecB] (n x w, w = n + nm), the regression's row
/// block is R_t = [C W_t | kron(u_t^T, I_p) | y_t], and
///   R^T R = [ sum W^T C^T C W   sum W^T C^T kron(u^T, I_p)   sum W^T C^T y ]
///           [        .          kron(sum u u^T, I_p)         vec sum y u^T ]
///           [        .                  .                    sum y^T y     ].
/// The W parts are what the two recursions (structured, modal) compute differently; the data
/// parts and the assembly are shared.
#pragma once

#include <Eigen/Core>

#include "reference/ident/detail/output_regressor.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::detail {

struct RegressionSums {
  Eigen::MatrixXd WW;  ///< w x w: sum W^T C^T C W (both triangles)
  Eigen::MatrixXd WD;  ///< w x pm: sum W^T C^T kron(u^T, I_p), column b p + c for D(c, b)
  Eigen::VectorXd Wy;  ///< w: sum W^T C^T y
  Eigen::MatrixXd uu;  ///< m x m: sum u u^T
  Eigen::MatrixXd yu;  ///< p x m: sum y u^T
  double yy = 0;       ///< sum y^T y
};

/// Adds a piece of the record to uu, yu (with D unknown) and yy.
void add_data_sums(const Experiment& piece, bool with_d, RegressionSums& sums);

/// G = sum R_t^T R_t, q x q in the column order of fold_output_regression (kX0BD or
/// kX0BNoFeedthrough; WD, uu and yu are read only for kX0BD).
Eigen::MatrixXd assemble_regression_gram(const RegressionSums& sums,
                                         Eigen::Index n,
                                         Eigen::Index m,
                                         Eigen::Index p,
                                         RegressorUnknowns unknowns);

}  // namespace locoid::detail
