#include "reference/ident/detail/output_gram.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/detail/modal_gram.hpp"

namespace locoid::detail {
namespace {

// Samples per chunk. The homogeneous part of a chunk is one (T rc) x n x w GEMM and its Gram one
// dsyrk of T rc rows; the in-chunk convolution costs 2 T rc n m flops per sample, so T trades
// BLAS efficiency (larger) against that convolution (smaller): for a leg model (n = 15, m = 3,
// rc = 12) 8, 16, 32 and 64 took 34, 33, 36 and 44 ms per 10 experiments of 1000 samples.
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

// The operators of a chunk of T samples starting at t0, which depend on A, F and T only.
// Rows of a chunk's stacked matrix V are ordered (i, k), row i T + k holding row i of F W_{t0+k}:
// then each B column block of V, seen as a T x (rc n) matrix, is one product of the in-chunk
// convolution matrix with gamma seen the same way, and sum_k u(t0+k) F W_{t0+k} is one product
// of the chunk's inputs with V seen as T x (rc w).
struct ChunkOperators {
  Eigen::Index T = 0;
  Eigen::MatrixXd gamma;    // T rc x n, row i T + k: row i of F A^k
  Eigen::MatrixXd powers;   // n^2 x T, column i: vec A^{T-1-i}
  Eigen::MatrixXd advance;  // A^T
};

ChunkOperators chunk_operators(const Eigen::MatrixXd& A, const Eigen::MatrixXd& F, Eigen::Index T) {
  const Eigen::Index n = A.rows(), rc = F.rows();
  ChunkOperators ops{T, Eigen::MatrixXd(T * rc, n), Eigen::MatrixXd(n * n, T), {}};
  Eigen::MatrixXd power = Eigen::MatrixXd::Identity(n, n), FA(rc, n);
  for (Eigen::Index k = 0; k < T; ++k) {
    FA.noalias() = F * power;
    for (Eigen::Index i = 0; i < rc; ++i) ops.gamma.row(i * T + k) = FA.row(i);
    ops.powers.col(T - 1 - k) = Eigen::Map<const Eigen::VectorXd>(power.data(), n * n);
    power = A * power;
  }
  ops.advance = std::move(power);
  return ops;
}

// Within a chunk, W_{t0+k} = A^k W_{t0} + Z_k with Z_k = [0 | sum_{i<k} u_b(t0+i) A^{k-1-i}]_b,
// so F W_{t0+k} = (F A^k) W_{t0} + F Z_k: one GEMM for the first term, one per input for the
// convolution, one dsyrk for the chunk's Gram. W_t carries over from one piece of the record
// (chunk_samples, read from the source) to the next, so the pieces' sums are the record's.
RegressionSums structured_regression_sums(const StateSpaceModel& model,
                                          const SampleSource& source,
                                          std::size_t experiment,
                                          Eigen::Index chunk_samples,
                                          bool with_d) {
  const Eigen::MatrixXd& A = model.A;
  const Eigen::Index n = A.rows(), p = model.C.rows(), m = source.inputs();
  const Eigen::Index N = source.samples(experiment);
  const Eigen::Index w = n + n * m;  // columns of W_t: x0, then vec B
  const OutputFactor f = output_factor(model.C);
  const Eigen::Index rc = f.F.rows();

  const ChunkOperators full = chunk_operators(A, f.F, std::min(kChunk, N));
  Eigen::MatrixXd W(n, w), next(n, w), V, convolution, h, h_chunk;
  W.leftCols(n).setIdentity();                            // A^0
  W.rightCols(n * m).setZero();                           // x_0 does not depend on B
  Eigen::MatrixXd WtMW = Eigen::MatrixXd::Zero(w, w);     // upper triangle only until the end
  Eigen::MatrixXd Vu = Eigen::MatrixXd::Zero(rc * w, m);  // col b: sum_t u_b(t) vec(F W_t)
  RegressionSums sums;
  sums.Wy = Eigen::VectorXd::Zero(w);
  sums.uu = Eigen::MatrixXd::Zero(m, m);
  sums.yu = Eigen::MatrixXd::Zero(p, m);
  for_each_chunk(
      source, experiment, 0, N, chunk_samples, [&](const Experiment& piece, Eigen::Index) {
        h.setZero(rc, piece.samples());  // rc x T: Q^T y_t
        detail::add_product(Op::kPlain, f.Qt, Op::kPlain, piece.y, h);
        for (Eigen::Index t0 = 0; t0 < piece.samples(); t0 += kChunk) {
          const Eigen::Index T = std::min(kChunk, piece.samples() - t0);
          const ChunkOperators tail = T == full.T ? ChunkOperators{} : chunk_operators(A, f.F, T);
          const ChunkOperators& ops = T == full.T ? full : tail;
          const auto inputs = piece.u.middleCols(t0, T);
          V.setZero(T * rc, w);
          detail::add_product(Op::kPlain, ops.gamma, Op::kPlain, W, V);
          const Eigen::Map<const Eigen::MatrixXd> gamma_view(ops.gamma.data(), T, rc * n);
          for (Eigen::Index b = 0; b < m; ++b) {
            convolution.setZero(T, T);  // (k, l): u_b(t0 + k - 1 - l) for l < k
            for (Eigen::Index k = 1; k < T; ++k)
              for (Eigen::Index l = 0; l < k; ++l) convolution(k, l) = inputs(b, k - 1 - l);
            Eigen::Map<Eigen::MatrixXd> block(V.col(n + b * n).data(), T, rc * n);
            detail::add_product(Op::kPlain, convolution, Op::kPlain, gamma_view, block);
          }
          add_gram_upper(V, WtMW);
          h_chunk = h.middleCols(t0, T).transpose();  // T x rc: entry i T + k is h_i(t0 + k)
          sums.Wy.noalias() +=
              V.transpose() * Eigen::Map<const Eigen::VectorXd>(h_chunk.data(), h_chunk.size());
          // As V^T u^T, (rc w) x m: on the SLICOT shapes (m = 3, rc w = 400, T = 16) OpenBLAS
          // ran this 1.4 ms per 10^4 samples against 1.9 for the m-row product u V.
          const Eigen::Map<const Eigen::MatrixXd> V_view(V.data(), T, rc * w);
          detail::add_product(Op::kTransposed, V_view, Op::kTransposed, inputs, Vu);
          // W_{t0+T} = A^T W_{t0} + Z_T, vec Z_T's block b = [A^{T-1} .. A^0] u_b(t0 .. t0+T-1).
          // Column b of the n^2 x m product is vec Z_T's block b, stored where next keeps it.
          next.setZero();
          Eigen::Map<Eigen::MatrixXd> Z(next.col(n).data(), n * n, m);
          detail::add_product(Op::kPlain, ops.powers, Op::kTransposed, inputs, Z);
          detail::add_product(Op::kPlain, ops.advance, Op::kPlain, W, next);
          W.swap(next);
        }
        add_data_sums(piece, with_d, sums);
      });
  WtMW.triangularView<Eigen::StrictlyLower>() = WtMW.transpose();
  sums.WW = std::move(WtMW);
  if (with_d) {
    // (C W)^T kron(u^T, I_p) column block b is sum_t u_b W^T C^T = (sum_t u_b (F W)^T) Q^T.
    sums.WD.resize(w, p * m);
    for (Eigen::Index b = 0; b < m; ++b)
      sums.WD.middleCols(b * p, p) =
          Eigen::Map<const Eigen::MatrixXd>(Vu.col(b).data(), rc, w).transpose() * f.Qt;
  }
  return sums;
}

}  // namespace

OutputRegressionGram::OutputRegressionGram(const StateSpaceModel& model,
                                           RegressorUnknowns unknowns,
                                           bool allow_modal)
    : model_(model), unknowns_(unknowns) {
  if (unknowns == RegressorUnknowns::kX0)
    throw std::logic_error("OutputRegressionGram: B must be unknown (bug in locoid)");
  if (allow_modal) modal_ = ModalRecursion::of(model.A, model.C);
}

Eigen::MatrixXd OutputRegressionGram::operator()(const SampleSource& source,
                                                 std::size_t experiment,
                                                 Eigen::Index chunk_samples) const {
  const bool with_d = unknowns_ == RegressorUnknowns::kX0BD;
  const RegressionSums sums =
      modal_ ? modal_->sums(source, experiment, chunk_samples, with_d)
             : structured_regression_sums(model_, source, experiment, chunk_samples, with_d);
  return assemble_regression_gram(
      sums, model_.states(), source.inputs(), model_.outputs(), unknowns_);
}

}  // namespace locoid::detail
