#include "reference/ident/detail/modal_gram.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <vector>

#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/singular_values.hpp"

namespace locoid::detail {
namespace {

// Samples per dsyrk: 256 columns of the w-row block keep OpenBLAS in its level-3 regime (the
// block is w x 256, 80 KiB for w = 40) while the recursions' state stays in registers and L1.
constexpr Eigen::Index kBlockSamples = 256;

// |z| below this is set to 0 between blocks. For the x0 sequences (|z| = 1 at t = 0) their
// products are below 1e-200 of the largest, far under eps; an input-driven sequence only gets
// there where the input has been 0 for long (or is itself of that size, no physical unit's).
// Decaying modes (lambda^t of |lambda| = 0.3 reaches it after 190 samples) would otherwise reach
// subnormal numbers, which the FPU handles ~100x slower.
constexpr double kNegligible = 1e-100;

void flush_negligible(Eigen::Ref<Eigen::ArrayXXcd> z) {
  z = (z.abs() < kNegligible).select(std::complex<double>(0, 0), z);
}

RealRows real_rows(const Eigen::VectorXcd& lambdas, const Eigen::MatrixXcd& V) {
  const Eigen::Index n = lambdas.size();
  RealRows rows{{},
                std::vector<Eigen::Index>(n),
                std::vector<Eigen::Index>(n, -1),
                std::vector<double>(n, 1.0),
                0};
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = lambdas(i);
    const bool second_of_pair = i > 0 && lambda.imag() != 0 &&
                                lambda == std::conj(lambdas(i - 1)) &&
                                V.col(i) == V.col(i - 1).conjugate();
    if (second_of_pair) {
      rows.re[i] = rows.re[i - 1];
      rows.im[i] = rows.im[i - 1];
      rows.sign[i] = -1;
      continue;
    }
    rows.representatives.push_back(i);
    rows.re[i] = rows.count++;
    if (lambda.imag() != 0) rows.im[i] = rows.count++;
  }
  return rows;
}

}  // namespace

std::optional<ModalRecursion> ModalRecursion::of(const Eigen::MatrixXd& A,
                                                 const Eigen::MatrixXd& C) {
  const EigenDecomposition eig = eigen_decomposition(A);  // unit-length columns
  if (!eig.converged) return std::nullopt;
  const Eigen::VectorXd sigma = singular_values(eig.vectors);
  if (!(sigma(sigma.size() - 1) > 0)) return std::nullopt;
  ModalRecursion r;
  r.condition_ = sigma(0) / sigma(sigma.size() - 1);
  if (!(r.condition_ <= kModalMaxCondition)) return std::nullopt;
  r.V_inverse_ = eig.vectors.partialPivLu().inverse();
  r.C_modal_ = C * eig.vectors;
  r.weights_ = r.C_modal_.adjoint() * r.C_modal_;
  r.rows_ = real_rows(eig.values, eig.vectors);
  const auto nrep = static_cast<Eigen::Index>(r.rows_.representatives.size());
  r.lambda_.resize(nrep);
  r.h_basis_ = Eigen::MatrixXd::Zero(C.rows(), r.rows_.count);
  for (Eigen::Index k = 0; k < nrep; ++k) {
    const Eigen::Index i = r.rows_.representatives[static_cast<std::size_t>(k)];
    r.lambda_(k) = eig.values(i);
    r.h_basis_.col(r.rows_.re[i]) = r.C_modal_.col(i).real();
    if (r.rows_.im[i] >= 0) r.h_basis_.col(r.rows_.im[i]) = -r.C_modal_.col(i).imag();
  }
  return r;
}

RegressionSums ModalRecursion::sums(const SampleSource& source,
                                    std::size_t experiment,
                                    Eigen::Index chunk_samples,
                                    bool with_d) const {
  const Eigen::Index n = C_modal_.cols(), m = source.inputs(), p = C_modal_.rows();
  const Eigen::Index w = n + n * m;  // sequence (a, i) at a n + i: a = 0 lambda_i^t, 1 + b xi_bi
  const RealRows& rows = rows_;
  const Eigen::Index nr = rows.count, nrep = lambda_.size();
  Eigen::ArrayXXcd z(nrep, 1 + m);  // the representatives' sequences at the current sample
  z.col(0).setOnes();
  z.rightCols(m).setZero();
  const Eigen::Index wr = (1 + m) * nr;
  Eigen::MatrixXd block(wr, kBlockSamples);            // real rows, sample by sample
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(wr, wr);   // block block^T, upper triangle
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(wr, m);    // block u^T
  Eigen::MatrixXd Zh = Eigen::MatrixXd::Zero(wr, nr);  // block h^T
  Eigen::MatrixXd h(nr, kBlockSamples);
  RegressionSums sums;
  sums.uu = Eigen::MatrixXd::Zero(m, m);
  sums.yu = Eigen::MatrixXd::Zero(p, m);
  for_each_chunk(
      source,
      experiment,
      0,
      source.samples(experiment),
      chunk_samples,
      [&](const Experiment& piece, Eigen::Index) {
        for (Eigen::Index t0 = 0; t0 < piece.samples(); t0 += kBlockSamples) {
          const Eigen::Index T = std::min(kBlockSamples, piece.samples() - t0);
          const auto u = piece.u.middleCols(t0, T);
          for (Eigen::Index k = 0; k < T; ++k) {
            for (Eigen::Index a = 0; a <= m; ++a)
              for (Eigen::Index r = 0; r < nrep; ++r) {
                const Eigen::Index i = rows.representatives[static_cast<std::size_t>(r)];
                block(a * nr + rows.re[i], k) = z(r, a).real();
                if (rows.im[i] >= 0) block(a * nr + rows.im[i], k) = z(r, a).imag();
              }
            // z(t + 1): lambda^{t+1} = lambda lambda^t, xi_b(t + 1) = lambda xi_b(t) + u_b(t).
            z.colwise() *= lambda_;
            for (Eigen::Index b = 0; b < m; ++b) z.col(1 + b) += u(b, k);
          }
          flush_negligible(z);
          const auto used = block.leftCols(T);
          h.leftCols(T).setZero();
          add_product(
              Op::kTransposed, h_basis_, Op::kPlain, piece.y.middleCols(t0, T), h.leftCols(T));
          add_gram_upper(used, S, Op::kPlain);
          add_product(Op::kPlain, used, Op::kTransposed, u, P);
          add_product(Op::kPlain, used, Op::kTransposed, h.leftCols(T), Zh);
        }
        add_data_sums(piece, with_d, sums);
      });
  S.triangularView<Eigen::StrictlyLower>() = S.transpose();

  // Sums of sequence (a, i) from its representative's real rows: z = re + i s im, s = -1 for the
  // conjugate of a pair; a row that does not exist (a real lambda's im) contributes 0.
  const auto re_row = [&](Eigen::Index a, Eigen::Index i) { return a * nr + rows.re[i]; };
  const auto im_row = [&](Eigen::Index a, Eigen::Index i) {
    return rows.im[i] < 0 ? Eigen::Index{-1} : a * nr + rows.im[i];
  };
  const auto entry = [](const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c) {
    return r < 0 || c < 0 ? 0.0 : M(r, c);
  };
  const Eigen::MatrixXcd& K = weights_;
  Eigen::MatrixXcd modal_ww(w, w);
  Eigen::VectorXcd zy(w);
  Eigen::MatrixXcd Pc(w, m);
  for (Eigen::Index a = 0; a <= m; ++a)
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index ra = re_row(a, i), ia = im_row(a, i);
      const double sa = rows.sign[i];
      for (Eigen::Index a2 = 0; a2 <= m; ++a2)
        for (Eigen::Index j = 0; j < n; ++j) {
          // sum conj(z_a) z_b = (re re + sa sb im im) + i (sb re_a im_b - sa im_a re_b).
          const Eigen::Index rb = re_row(a2, j), ib = im_row(a2, j);
          const double sb = rows.sign[j];
          const std::complex<double> sum(S(ra, rb) + sa * sb * entry(S, ia, ib),
                                         sb * entry(S, ra, ib) - sa * entry(S, ia, rb));
          modal_ww(a * n + i, a2 * n + j) = K(i, j) * sum;
        }
      // sum conj(z) h_i over real rows: (re hr + im hi) + i (re hi - im hr), conjugated for a
      // pair's second member (its z and h are both the representative's conjugates).
      const Eigen::Index hr = rows.re[i], hi = rows.im[i];
      const std::complex<double> zh(Zh(ra, hr) + entry(Zh, ia, hi),
                                    entry(Zh, ra, hi) - entry(Zh, ia, hr));
      zy(a * n + i) = sa > 0 ? zh : std::conj(zh);
      for (Eigen::Index b = 0; b < m; ++b)
        Pc(a * n + i, b) = std::complex<double>(P(ra, b), -sa * entry(P, ia, b));
    }
  // J = I_{1+m} kron V^{-1} maps (x0, vec B) to the modal unknowns; J^H X J as V^{-H} on each
  // row block, then V^{-1} on each column block: 2 (1 + m) products into kept buffers, where a
  // product per pair of blocks made (1 + m)^2 of them and a temporary each (on a 38-sample
  // record, m 5, the allocations were a tenth of identify: callgrind).
  const Eigen::MatrixXcd& Vi = V_inverse_;
  const auto Vi_h = Vi.adjoint();
  Eigen::MatrixXcd left(w, w), column(w, n);
  for (Eigen::Index a = 0; a <= m; ++a)
    left.middleRows(a * n, n).noalias() = Vi_h * modal_ww.middleRows(a * n, n);
  sums.WW.resize(w, w);
  for (Eigen::Index a2 = 0; a2 <= m; ++a2) {
    column.noalias() = left.middleCols(a2 * n, n) * Vi;
    sums.WW.middleCols(a2 * n, n) = column.real();
  }
  sums.Wy.resize(w);
  Eigen::VectorXcd zy_block(n);
  for (Eigen::Index a = 0; a <= m; ++a) {
    zy_block.noalias() = Vi_h * zy.segment(a * n, n);
    sums.Wy.segment(a * n, n) = zy_block.real();
  }
  if (with_d) {
    // Column b p + c: sum conj(z_(a,i)) conj(C~_ci) u_b; for each a, every b in one product.
    sums.WD.resize(w, p * m);
    const Eigen::MatrixXcd Cm_h = C_modal_.adjoint();
    Eigen::MatrixXcd scaled(n, p * m), row_block(n, p * m);
    for (Eigen::Index a = 0; a <= m; ++a) {
      for (Eigen::Index b = 0; b < m; ++b)
        scaled.middleCols(b * p, p) = Pc.col(b).segment(a * n, n).asDiagonal() * Cm_h;
      row_block.noalias() = Vi_h * scaled;
      sums.WD.middleRows(a * n, n) = row_block.real();
    }
  }
  return sums;
}

}  // namespace locoid::detail
