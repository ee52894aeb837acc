#include "reference/ident/output_gram.hpp"

#include <stdexcept>

namespace locoid::detail {

Eigen::MatrixXd output_regression_gram(const StateSpaceModel& model,
                                       const Experiment& experiment,
                                       RegressorUnknowns unknowns) {
  if (unknowns == RegressorUnknowns::kX0)
    throw std::logic_error("output_regression_gram: B must be unknown (bug in locoid)");
  const Eigen::MatrixXd& A = model.A;
  const Eigen::MatrixXd& C = model.C;
  const Eigen::Index n = A.rows(), p = C.rows(), m = experiment.u.rows();
  const Eigen::Index w = n + n * m;  // columns of W_t: x0, then vec B
  const bool with_d = unknowns == RegressorUnknowns::kX0BD;
  const Eigen::Index q = regressor_columns(n, m, p, unknowns);

  const Eigen::MatrixXd CtC = C.transpose() * C;
  Eigen::MatrixXd W(n, w), next(n, w);
  W.leftCols(n).setIdentity();   // A^0
  W.rightCols(n * m).setZero();  // x_0 does not depend on B
  Eigen::MatrixXd WtMW = Eigen::MatrixXd::Zero(w, w), CtCW(n, w);
  Eigen::MatrixXd uW = Eigen::MatrixXd::Zero(w, n * m);  // block b: sum_t u_b(t) W_t^T
  Eigen::VectorXd Wty = Eigen::VectorXd::Zero(w);        // sum_t W_t^T C^T y_t
  Eigen::MatrixXd uu = Eigen::MatrixXd::Zero(m, m), yu = Eigen::MatrixXd::Zero(p, m);
  double yy = 0;
  for (Eigen::Index t = 0; t < experiment.samples(); ++t) {
    const auto u_t = experiment.u.col(t);
    const auto y_t = experiment.y.col(t);
    CtCW.noalias() = CtC * W;
    WtMW.noalias() += W.transpose() * CtCW;
    Wty.noalias() += W.transpose() * (C.transpose() * y_t);
    for (Eigen::Index b = 0; b < m; ++b)
      uW.middleCols(b * n, n).noalias() += u_t(b) * W.transpose();
    uu.noalias() += u_t * u_t.transpose();
    yu.noalias() += y_t * u_t.transpose();
    yy += y_t.squaredNorm();
    // W_{t+1} = [A^{t+1} | A X_t + kron(u_t^T, I_n)]
    next.noalias() = A * W;
    for (Eigen::Index b = 0; b < m; ++b) next.middleCols(n + b * n, n).diagonal().array() += u_t(b);
    W.swap(next);
  }

  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(q, q);
  G.topLeftCorner(w, w) = WtMW;
  const Eigen::Index d0 = w, y = q - 1;
  if (with_d) {
    for (Eigen::Index b = 0; b < m; ++b) {
      // (C W)^T kron(u^T, I_p) column block b is u_b W^T C^T.
      G.block(0, d0 + b * p, w, p) = uW.middleCols(b * n, n) * C.transpose();
      for (Eigen::Index b2 = 0; b2 < m; ++b2)
        G.block(d0 + b * p, d0 + b2 * p, p, p).diagonal().setConstant(uu(b, b2));
      G.block(d0 + b * p, y, p, 1) = yu.col(b);
    }
    G.block(d0, 0, p * m, w) = G.block(0, d0, w, p * m).transpose();
  }
  G.block(0, y, w, 1) = Wty;
  G.row(y).head(y) = G.col(y).head(y).transpose();
  G(y, y) = yy;
  return G;
}

}  // namespace locoid::detail
