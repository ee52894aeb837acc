#include "reference/ident/output_gram.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "reference/ident/lapack.hpp"

namespace locoid::detail {
namespace {

// Samples per chunk. The homogeneous part of a chunk is one (T rc) x n x w GEMM and its Gram one
// dsyrk of T rc rows; the in-chunk convolution costs T / 2 block updates per sample, so T trades
// BLAS efficiency (larger) against that convolution (smaller). 16 was fastest for the paper's
// sizes (n = 10..15, rc <= 15).
constexpr Eigen::Index kChunk = 16;

// C = Q F with F (rc x n, rc = min(p, n)) upper trapezoidal, so C^T C = F^T F and
// W^T C^T y = (F W)^T (Q^T y): the regression's Gram only ever needs F W_t and Q^T y_t.
struct OutputFactor {
  Eigen::MatrixXd F;   // rc x n
  Eigen::MatrixXd Qt;  // rc x p
};

OutputFactor output_factor(const Eigen::MatrixXd& C) {
  const Eigen::Index p = C.rows(), n = C.cols(), rc = std::min(p, n);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(C);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(p, rc);
  return {qr.matrixQR().topRows(rc).triangularView<Eigen::Upper>(), Q.transpose()};
}

}  // namespace

Eigen::MatrixXd output_regression_gram(const StateSpaceModel& model,
                                       const Experiment& experiment,
                                       RegressorUnknowns unknowns) {
  if (unknowns == RegressorUnknowns::kX0)
    throw std::logic_error("output_regression_gram: B must be unknown (bug in locoid)");
  const Eigen::MatrixXd& A = model.A;
  const Eigen::Index n = A.rows(), p = model.C.rows(), m = experiment.u.rows();
  const Eigen::Index N = experiment.samples();
  const Eigen::Index w = n + n * m;  // columns of W_t: x0, then vec B
  const bool with_d = unknowns == RegressorUnknowns::kX0BD;
  const Eigen::Index q = regressor_columns(n, m, p, unknowns);
  const OutputFactor f = output_factor(model.C);
  const Eigen::Index rc = f.F.rows();

  // Within a chunk starting at t0, W_{t0+k} = A^k W_{t0} + Z_k with
  // Z_k = [0 | sum_{i<k} u_b(t0+i) A^{k-1-i}]_b, so F W_{t0+k} = Gamma_k W_{t0} + F Z_k with
  // Gamma_k = F A^k: the stacked rows of a chunk are one GEMM plus a short convolution.
  std::vector<Eigen::MatrixXd> power(kChunk + 1);  // A^k
  power[0] = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= kChunk; ++k)
    power[static_cast<std::size_t>(k)] = A * power[static_cast<std::size_t>(k - 1)];
  Eigen::MatrixXd Gamma(kChunk * rc, n);  // block k: F A^k
  for (Eigen::Index k = 0; k < kChunk; ++k)
    Gamma.middleRows(k * rc, rc) = f.F * power[static_cast<std::size_t>(k)];

  const Eigen::MatrixXd h = f.Qt * experiment.y;  // rc x N: Q^T y_t
  Eigen::MatrixXd W(n, w), next(n, w);
  W.leftCols(n).setIdentity();                            // A^0
  W.rightCols(n * m).setZero();                           // x_0 does not depend on B
  Eigen::MatrixXd V(kChunk * rc, w);                      // rows k rc .. k rc + rc: F W_{t0+k}
  Eigen::MatrixXd WtMW = Eigen::MatrixXd::Zero(w, w);     // upper triangle only until the end
  Eigen::MatrixXd uV = Eigen::MatrixXd::Zero(w, m * rc);  // block b: sum_t u_b(t) (F W_t)^T
  Eigen::VectorXd Wty = Eigen::VectorXd::Zero(w);         // sum_t W_t^T C^T y_t
  for (Eigen::Index t0 = 0; t0 < N; t0 += kChunk) {
    const Eigen::Index T = std::min(kChunk, N - t0), rows = T * rc;
    V.topRows(rows).setZero();
    add_product(Op::kPlain, Gamma.topRows(rows), Op::kPlain, W, V.topRows(rows));
    for (Eigen::Index b = 0; b < m; ++b)
      for (Eigen::Index k = 1; k < T; ++k)
        for (Eigen::Index i = 0; i < k; ++i)
          V.block(k * rc, n + b * n, rc, n) +=
              experiment.u(b, t0 + i) * Gamma.middleRows((k - 1 - i) * rc, rc);
    add_gram_upper(V.topRows(rows), WtMW);
    const Eigen::Map<const Eigen::VectorXd> h_chunk(h.col(t0).data(), rows);
    Wty.noalias() += V.topRows(rows).transpose() * h_chunk;
    for (Eigen::Index k = 0; k < T; ++k)
      for (Eigen::Index b = 0; b < m; ++b)
        uV.middleCols(b * rc, rc).noalias() +=
            experiment.u(b, t0 + k) * V.middleRows(k * rc, rc).transpose();
    // W_{t0+T} = A^T W_{t0} + Z_T.
    next.noalias() = power[static_cast<std::size_t>(T)] * W;
    for (Eigen::Index b = 0; b < m; ++b)
      for (Eigen::Index i = 0; i < T; ++i)
        next.middleCols(n + b * n, n) +=
            experiment.u(b, t0 + i) * power[static_cast<std::size_t>(T - 1 - i)];
    W.swap(next);
  }
  WtMW.triangularView<Eigen::StrictlyLower>() = WtMW.transpose();

  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(q, q);
  G.topLeftCorner(w, w) = WtMW;
  const Eigen::Index d0 = w, y = q - 1;
  if (with_d) {
    const Eigen::MatrixXd uu = experiment.u * experiment.u.transpose();
    const Eigen::MatrixXd yu = experiment.y * experiment.u.transpose();
    for (Eigen::Index b = 0; b < m; ++b) {
      // (C W)^T kron(u^T, I_p) column block b is sum_t u_b W^T C^T = (sum_t u_b (F W)^T) Q^T.
      G.block(0, d0 + b * p, w, p) = uV.middleCols(b * rc, rc) * f.Qt;
      for (Eigen::Index b2 = 0; b2 < m; ++b2)
        G.block(d0 + b * p, d0 + b2 * p, p, p).diagonal().setConstant(uu(b, b2));
      G.block(d0 + b * p, y, p, 1) = yu.col(b);
    }
    G.block(d0, 0, p * m, w) = G.block(0, d0, w, p * m).transpose();
  }
  G.block(0, y, w, 1) = Wty;
  G.row(y).head(y) = G.col(y).head(y).transpose();
  G(y, y) = experiment.y.squaredNorm();
  return G;
}

}  // namespace locoid::detail
