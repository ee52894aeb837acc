#include "reference/ident/detail/regression_sums.hpp"

namespace locoid::detail {

void add_data_sums(const Experiment& piece, bool with_d, RegressionSums& sums) {
  if (with_d) {
    sums.uu.noalias() += piece.u * piece.u.transpose();
    sums.yu.noalias() += piece.y * piece.u.transpose();
  }
  sums.yy += piece.y.squaredNorm();
}

Eigen::MatrixXd assemble_regression_gram(const RegressionSums& sums,
                                         Eigen::Index n,
                                         Eigen::Index m,
                                         Eigen::Index p,
                                         RegressorUnknowns unknowns) {
  const Eigen::Index w = n + n * m, q = regressor_columns(n, m, p, unknowns), y = q - 1;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(q, q);
  G.topLeftCorner(w, w) = sums.WW;
  if (unknowns == RegressorUnknowns::kX0BD) {
    const Eigen::Index d0 = w;
    G.block(0, d0, w, p * m) = sums.WD;
    for (Eigen::Index b = 0; b < m; ++b) {
      for (Eigen::Index b2 = 0; b2 < m; ++b2)
        G.block(d0 + b * p, d0 + b2 * p, p, p).diagonal().setConstant(sums.uu(b, b2));
      G.block(d0 + b * p, y, p, 1) = sums.yu.col(b);
    }
    G.block(d0, 0, p * m, w) = sums.WD.transpose();
  }
  G.block(0, y, w, 1) = sums.Wy;
  G.row(y).head(y) = G.col(y).head(y).transpose();
  G(y, y) = sums.yy;
  return G;
}

}  // namespace locoid::detail
