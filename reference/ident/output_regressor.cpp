#include "reference/ident/detail/output_regressor.hpp"

#include <algorithm>

namespace locoid::detail {
namespace {

// Samples per folded block: 512 p rows keep the block in cache-friendly sizes while the QR of
// [R; block] stays dominated by the block rows (R has at most ~ n + (n+p) m + 1 rows).
constexpr Eigen::Index kChunkSamples = 512;

}  // namespace

Eigen::Index regressor_columns(Eigen::Index n,
                               Eigen::Index m,
                               Eigen::Index p,
                               RegressorUnknowns unknowns) {
  switch (unknowns) {
    case RegressorUnknowns::kX0:
      return n + 1;
    case RegressorUnknowns::kX0BD:
      return n + n * m + p * m + 1;
    case RegressorUnknowns::kX0BNoFeedthrough:
      return n + n * m + 1;
  }
  return 0;
}

void fold_output_regression(const StateSpaceModel& model,
                            const SampleSource& source,
                            std::size_t experiment,
                            RegressorUnknowns unknowns,
                            QrAccumulator& acc,
                            Eigen::Index chunk_samples) {
  const Eigen::MatrixXd& A = model.A;
  const Eigen::MatrixXd& C = model.C;
  const Eigen::Index n = A.rows(), p = C.rows(), m = source.inputs(), q = acc.cols();
  const bool estimate_b = unknowns != RegressorUnknowns::kX0;
  const bool estimate_d = unknowns == RegressorUnknowns::kX0BD;

  // The recursions carry over from one piece of the record to the next.
  Eigen::MatrixXd CAt = C;                                               // C A^t, the x0 columns
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, estimate_b ? n * m : 0);  // d x_t / d vec B
  Eigen::VectorXd x_forced = Eigen::VectorXd::Zero(n);  // forced state when B is known
  Eigen::MatrixXd block(kChunkSamples * p, q);
  const Eigen::Index N = source.samples(experiment);
  for_each_chunk(
      source, experiment, 0, N, chunk_samples, [&](const Experiment& piece, Eigen::Index) {
        for (Eigen::Index t0 = 0; t0 < piece.samples(); t0 += kChunkSamples) {
          const Eigen::Index T = std::min(kChunkSamples, piece.samples() - t0);
          block.setZero();
          for (Eigen::Index k = 0; k < T; ++k) {
            const Eigen::Index t = t0 + k;
            const auto u_t = piece.u.col(t);
            auto rows = block.middleRows(k * p, p);
            rows.leftCols(n) = CAt;
            Eigen::Index col = n;
            if (estimate_b) {
              rows.middleCols(col, n * m).noalias() = C * X;
              col += n * m;
            }
            if (estimate_d) {
              for (Eigen::Index b = 0; b < m; ++b)
                rows.middleCols(col + b * p, p).diagonal().setConstant(u_t(b));
              col += p * m;
            }
            if (estimate_b) {
              rows.col(col) = piece.y.col(t);
              // X_{t+1} = A X_t + kron(u_t^T, I_n): column block b is d x / d B(:, b).
              X = A * X;
              for (Eigen::Index b = 0; b < m; ++b)
                X.middleCols(b * n, n).diagonal().array() += u_t(b);
            } else {
              rows.col(col) = piece.y.col(t) - C * x_forced - model.D * u_t;
              x_forced = A * x_forced + model.B * u_t;
            }
            CAt = CAt * A;
          }
          acc.add_rows(block.topRows(T * p));
        }
      });
}

void fold_output_regression(const StateSpaceModel& model,
                            const Experiment& experiment,
                            RegressorUnknowns unknowns,
                            QrAccumulator& acc) {
  const MemorySource one({&experiment, 1});
  fold_output_regression(model, one, 0, unknowns, acc, kDefaultChunkSamples);
}

}  // namespace locoid::detail
