#include "reference/ident/detail/lapack.hpp"

#include <cblas.h>
#include <lapacke.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace locoid::detail {
namespace {

void check_argument(lapack_int info, const char* routine) {
  if (info < 0)
    throw std::logic_error(std::string("LAPACKE_") + routine + ": argument " +
                           std::to_string(-info) + " is invalid (bug in locoid)");
}

// Orthogonality loss per row of the bidiagonal accepted from dbdsvdx, in units of eps: dgesdd's
// vectors reach ~1e-15 on the L32 blocks; 1e3 eps per row leaves room and catches the ~1e-2 loss.
constexpr double kOrthogonalityTolerance = 1e3 * std::numeric_limits<double>::epsilon();

}  // namespace

Eigen::MatrixXd qr_r(Eigen::MatrixXd& A) {
  const auto rows = static_cast<lapack_int>(A.rows());
  const auto cols = static_cast<lapack_int>(A.cols());
  if (rows < cols) throw std::logic_error("qr_r: needs rows >= cols (bug in locoid)");
  Eigen::VectorXd tau(cols);
  const lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, rows, cols, A.data(), rows, tau.data());
  check_argument(info, "dgeqrf");
  return A.topRows(cols).triangularView<Eigen::Upper>();
}

void fold_rows(Eigen::MatrixXd& R, Eigen::MatrixXd& B, Eigen::Index b_upper_rows) {
  const auto n = static_cast<lapack_int>(R.cols());
  const auto rows = static_cast<lapack_int>(B.rows());
  if (rows == 0) return;
  // Block size of the compact WY update: LAPACK's nb for dtpqrt; 64 reaches ~90% of dgeqrf on
  // this hardware (measured with the R-factor benchmarks, benchmarks/README.md).
  const lapack_int nb = std::max<lapack_int>(1, std::min<lapack_int>(64, n));
  Eigen::MatrixXd T(nb, n);
  const lapack_int info = LAPACKE_dtpqrt(LAPACK_COL_MAJOR,
                                         rows,
                                         n,
                                         static_cast<lapack_int>(b_upper_rows),
                                         nb,
                                         R.data(),
                                         static_cast<lapack_int>(R.rows()),
                                         B.data(),
                                         rows,
                                         T.data(),
                                         nb);
  check_argument(info, "dtpqrt");
}

Eigen::Index fold_rows_to_rank(Eigen::MatrixXd& R,
                               Eigen::MatrixXd& B,
                               double drop,
                               Eigen::Index boundary) {
  const Eigen::Index n = R.cols(), rows = B.rows();
  if (rows == 0) return n;
  constexpr Eigen::Index kPanel = 64;  // fold_rows's nb: the same level-3 regime
  const double limit = drop * drop * B.squaredNorm();
  Eigen::MatrixXd T(kPanel, kPanel);
  std::vector<double> work(static_cast<std::size_t>(kPanel * n));  // both routines' need
  const auto ld_r = static_cast<lapack_int>(R.rows()), ld_b = static_cast<lapack_int>(rows);
  for (Eigen::Index j = 0; j < n;) {
    Eigen::Index width = std::min(kPanel, n - j);
    if (boundary > j && boundary < j + width) width = boundary - j;
    const auto w = static_cast<lapack_int>(width);
    const auto rest = static_cast<lapack_int>(n - j - w);
    // The _work entry points: finite data (check_source) need no NaN scan of B per panel.
    lapack_int info = LAPACKE_dtpqrt_work(LAPACK_COL_MAJOR,
                                          static_cast<lapack_int>(rows),
                                          w,
                                          0,
                                          w,
                                          &R(j, j),
                                          ld_r,
                                          &B(0, j),
                                          ld_b,
                                          T.data(),
                                          kPanel,
                                          work.data());
    check_argument(info, "dtpqrt");
    if (rest == 0) return n;
    info = LAPACKE_dtpmqrt_work(LAPACK_COL_MAJOR,
                                'L',
                                'T',
                                static_cast<lapack_int>(rows),
                                rest,
                                w,
                                0,
                                w,
                                &B(0, j),
                                ld_b,
                                T.data(),
                                kPanel,
                                &R(j, j + w),
                                ld_r,
                                &B(0, j + w),
                                ld_b,
                                work.data());
    check_argument(info, "dtpmqrt");
    j += width;
    if (B.rightCols(rest).squaredNorm() <= limit) {
      // Columns past the rank leave a diagonal at rounding level: the next fold ends a panel at
      // the last one above it.
      const double floor = drop * R.norm();
      Eigen::Index rank = j;
      while (rank > 0 && std::abs(R(rank - 1, rank - 1)) <= floor) --rank;
      return rank;
    }
  }
  return n;
}

bool cholesky_lower(Eigen::MatrixXd& G, double& rcond) {
  const auto n = static_cast<lapack_int>(G.rows());
  const double anorm = G.cwiseAbs().colwise().sum().maxCoeff();  // 1-norm, before dpotrf
  // The _work entry point: the Gram of finite data (check_source) needs no NaN scan.
  const lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', n, G.data(), n);
  check_argument(info, "dpotrf");
  if (info > 0) {
    rcond = 0;
    return false;
  }
  rcond = cholesky_rcond(G, anorm);
  G.triangularView<Eigen::StrictlyUpper>().setZero();
  return true;
}

double cholesky_rcond(const Eigen::Ref<const Eigen::MatrixXd>& L, double anorm) {
  const auto n = static_cast<lapack_int>(L.rows());
  if (n == 0) return 1;
  if (!(anorm > 0)) return 0;
  // dpocon's estimate (Higham's dlacn2 on G^{-1} = L^{-T} L^{-1}) with Eigen's triangular solves
  // in place of dlatrs: dlatrs scales each solve against overflow, and its setup was a fifth of
  // identify's cost on a 38-sample record (callgrind). An overflow here gives a non-finite
  // estimate, reported as rcond 0: the caller's safe side (the stream R factor).
  Eigen::VectorXd x(n), v(n);
  std::vector<lapack_int> sign(static_cast<std::size_t>(n));
  lapack_int kase = 0, state[3] = {0, 0, 0};
  double inverse_norm = 0;
  const auto lower = L.triangularView<Eigen::Lower>();
  for (;;) {
    LAPACKE_dlacn2_work(n, v.data(), x.data(), sign.data(), &inverse_norm, &kase, state);
    if (kase == 0) break;
    lower.solveInPlace(x);              // L^{-1} x
    lower.transpose().solveInPlace(x);  // then L^{-T}: G is symmetric, kase 1 and 2 alike
    if (!x.allFinite()) return 0;
  }
  if (!(inverse_norm > 0) || !std::isfinite(inverse_norm)) return 0;
  return (1 / inverse_norm) / anorm;
}

double spd_condition(const Eigen::Ref<const Eigen::MatrixXd>& S) {
  const Eigen::Index n = S.rows();
  if (n == 0) return 1;
  if (!S.allFinite()) return std::numeric_limits<double>::infinity();  // overflowed sums
  // Eigen's tridiagonal form, then LAPACK's root-free QL (dsterf): on the small normal equations
  // (n <= ~100) Eigen's dsytrd twin avoids OpenBLAS's per-column level-2 calls, and dsterf takes
  // half the time of Eigen's QL with eigenvectors off (callgrind, 38-sample record).
  const Eigen::Tridiagonalization<Eigen::MatrixXd> tri(S);
  Eigen::VectorXd d = tri.diagonal(), e = tri.subDiagonal();
  e.conservativeResize(std::max<Eigen::Index>(n - 1, 1));
  // Sums near overflow can overflow in the reduction: no positive definite matrix to speak of.
  if (!d.allFinite() || !e.allFinite()) return std::numeric_limits<double>::infinity();
  const lapack_int info = LAPACKE_dsterf_work(static_cast<lapack_int>(n), d.data(), e.data());
  check_argument(info, "dsterf");
  if (info > 0) return std::numeric_limits<double>::infinity();  // QL did not converge
  const double lo = d(0), hi = d(n - 1);
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

LeftSvd left_svd(Eigen::MatrixXd A) {
  const auto rows = static_cast<lapack_int>(A.rows());
  const auto cols = static_cast<lapack_int>(A.cols());
  const lapack_int k = std::min(rows, cols);
  LeftSvd out{Eigen::MatrixXd(rows, k), Eigen::VectorXd(k)};
  Eigen::MatrixXd VT(k, cols);
  const lapack_int info = LAPACKE_dgesdd(LAPACK_COL_MAJOR,
                                         'S',
                                         rows,
                                         cols,
                                         A.data(),
                                         rows,
                                         out.sigma.data(),
                                         out.U.data(),
                                         rows,
                                         VT.data(),
                                         k);
  check_argument(info, "dgesdd");
  if (info > 0)
    throw NumericalError("SVD did not converge (LAPACK dgesdd info " + std::to_string(info) + ")");
  return out;
}

LeadingSvd::LeadingSvd(Eigen::MatrixXd A) : reduced_(std::move(A)) {
  const auto rows = static_cast<lapack_int>(reduced_.rows());
  const auto cols = static_cast<lapack_int>(reduced_.cols());
  const lapack_int k = std::min(rows, cols);
  uplo_ = rows >= cols ? 'U' : 'L';
  diagonal_.resize(k);
  off_diagonal_.resize(std::max<lapack_int>(k - 1, 1));
  tau_q_.resize(k);
  Eigen::VectorXd tau_p(k);
  check_argument(LAPACKE_dgebrd(LAPACK_COL_MAJOR,
                                rows,
                                cols,
                                reduced_.data(),
                                rows,
                                diagonal_.data(),
                                off_diagonal_.data(),
                                tau_q_.data(),
                                tau_p.data()),
                 "dgebrd");
  sigma_ = diagonal_;
  Eigen::VectorXd e = off_diagonal_;
  const lapack_int info = LAPACKE_dbdsqr(LAPACK_COL_MAJOR,
                                         uplo_,
                                         k,
                                         0,
                                         0,
                                         0,
                                         sigma_.data(),
                                         e.data(),
                                         nullptr,
                                         1,
                                         nullptr,
                                         1,
                                         nullptr,
                                         1);
  check_argument(info, "dbdsqr");
  if (info > 0)
    throw NumericalError("SVD did not converge (LAPACK dbdsqr info " + std::to_string(info) + ")");
}

Eigen::MatrixXd LeadingSvd::leading_left_vectors(Eigen::Index k) const {
  const auto rows = static_cast<lapack_int>(reduced_.rows());
  const auto cols = static_cast<lapack_int>(reduced_.cols());
  const auto nb = static_cast<lapack_int>(diagonal_.size());
  const auto wanted = static_cast<lapack_int>(k);
  if (wanted < 1 || wanted > nb)
    throw std::logic_error("leading_left_vectors: k out of range (bug in locoid)");
  // dbdsvdx finds the singular triplets as eigenpairs of the 2N x 2N Golub-Kahan matrix, whose
  // eigenvalues are +-sigma_i. Its documentation sizes S as N and Z as "at least K = NS+1
  // columns", but with RANGE = 'I' it asks dstevx for every eigenvalue in an interval widened by
  // 2 N ulp sigma_max, and only trims the surplus afterwards: clustered values count, a zero
  // singular value counts twice (+0 and -0) and adds one more vector, and a zero inside the
  // bidiagonal (a split) parks a vector in column N + 1. Each diagonal block of size ntgk
  // yields at most ntgk values, so S and the columns of Z are bounded by 2N + 1 (valgrind showed
  // writes past N values of S and past IU - IL + 1 columns of Z on rank-deficient and clustered
  // spectra). Rows 0..nb-1 of Z hold the left vectors of B, the right ones follow.
  const lapack_int slots = 2 * nb + 1;
  Eigen::VectorXd d = diagonal_, e = off_diagonal_, s(slots);
  Eigen::MatrixXd z(2 * nb, slots);
  std::vector<lapack_int> superb(12 * static_cast<std::size_t>(nb));
  lapack_int found = 0;
  lapack_int info = LAPACKE_dbdsvdx(LAPACK_COL_MAJOR,
                                    uplo_,
                                    'V',
                                    'I',
                                    nb,
                                    d.data(),
                                    e.data(),
                                    0,
                                    0,
                                    1,
                                    wanted,
                                    &found,
                                    s.data(),
                                    z.data(),
                                    2 * nb,
                                    superb.data());
  check_argument(info, "dbdsvdx");
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(rows, wanted);
  U.topRows(nb) = z.topLeftCorner(nb, wanted);
  // dbdsvdx's inverse iteration loses orthogonality between vectors of singular values at
  // rounding level (an order above the numerical rank gives ||U^T U - I|| ~ 4e-2): then, as when
  // it fails, the vectors come from dbdsqr, which is slower (all nb vectors) but orthogonal to
  // working precision.
  const double orthogonality =
      (U.topRows(nb).transpose() * U.topRows(nb) - Eigen::MatrixXd::Identity(wanted, wanted))
          .norm();
  if (info > 0 || found != wanted || !(orthogonality <= kOrthogonalityTolerance * nb)) {
    Eigen::MatrixXd vectors = Eigen::MatrixXd::Identity(nb, nb);
    d = diagonal_;
    e = off_diagonal_;
    info = LAPACKE_dbdsqr(LAPACK_COL_MAJOR,
                          uplo_,
                          nb,
                          0,
                          nb,
                          0,
                          d.data(),
                          e.data(),
                          nullptr,
                          1,
                          vectors.data(),
                          nb,
                          nullptr,
                          1);
    check_argument(info, "dbdsqr");
    if (info > 0)
      throw NumericalError("SVD did not converge (LAPACK dbdsvdx, then dbdsqr info " +
                           std::to_string(info) + ")");
    U.topRows(nb) = vectors.leftCols(wanted);
  }
  info = LAPACKE_dormbr(LAPACK_COL_MAJOR,
                        'Q',
                        'L',
                        'N',
                        rows,
                        wanted,
                        cols,
                        reduced_.data(),
                        rows,
                        tau_q_.data(),
                        U.data(),
                        rows);
  check_argument(info, "dormbr");
  return U;
}

GramLeadingSvd::GramLeadingSvd(const Eigen::Ref<const Eigen::MatrixXd>& A)
    : reduced_(Eigen::MatrixXd::Zero(A.rows(), A.rows())) {
  const auto n = static_cast<lapack_int>(A.rows());
  const Eigen::Index k = std::min(A.rows(), A.cols());
  diagonal_.resize(A.rows());
  off_diagonal_.resize(std::max<Eigen::Index>(A.rows(), 1));  // dstemr's e has n entries
  tau_.resize(std::max<Eigen::Index>(A.rows() - 1, 1));
  sigma_.resize(k);
  if (n == 0) return;
  add_gram_upper(A, reduced_, Op::kPlain);  // A A^T
  check_argument(LAPACKE_dsytrd(LAPACK_COL_MAJOR,
                                'U',
                                n,
                                reduced_.data(),
                                n,
                                diagonal_.data(),
                                off_diagonal_.data(),
                                tau_.data()),
                 "dsytrd");
  Eigen::VectorXd lambda = diagonal_, e = off_diagonal_;
  const lapack_int info = LAPACKE_dsterf(n, lambda.data(), e.data());
  check_argument(info, "dsterf");
  if (info > 0)
    throw NumericalError("eigenvalues did not converge (LAPACK dsterf info " +
                         std::to_string(info) + ")");
  // Ascending eigenvalues; rounding can leave the zero ones slightly negative.
  for (Eigen::Index i = 0; i < k; ++i) sigma_(i) = std::sqrt(std::max(lambda(n - 1 - i), 0.0));
}

Eigen::MatrixXd GramLeadingSvd::leading_left_vectors(Eigen::Index k) const {
  const auto n = static_cast<lapack_int>(diagonal_.size());
  if (k < 1 || k > sigma_.size())
    throw std::logic_error("leading_left_vectors: k out of range (bug in locoid)");
  const auto wanted = static_cast<lapack_int>(k);
  Eigen::VectorXd d = diagonal_, e = off_diagonal_, w(n);
  Eigen::MatrixXd z(n, wanted);
  std::vector<lapack_int> support(2 * static_cast<std::size_t>(wanted));
  lapack_int found = 0;
  lapack_logical tryrac = 1;
  lapack_int info = LAPACKE_dstemr(LAPACK_COL_MAJOR,
                                   'V',
                                   'I',
                                   n,
                                   d.data(),
                                   e.data(),
                                   0,
                                   0,
                                   n - wanted + 1,
                                   n,
                                   &found,
                                   w.data(),
                                   z.data(),
                                   n,
                                   wanted,
                                   support.data(),
                                   &tryrac);
  check_argument(info, "dstemr");
  if (info > 0 || found != wanted) {
    Eigen::MatrixXd all(n, n);
    d = diagonal_;
    e = off_diagonal_;
    info = LAPACKE_dsteqr(LAPACK_COL_MAJOR, 'I', n, d.data(), e.data(), all.data(), n);
    check_argument(info, "dsteqr");
    if (info > 0)
      throw NumericalError("eigenvectors did not converge (LAPACK dstemr, then dsteqr info " +
                           std::to_string(info) + ")");
    z = all.rightCols(wanted);
  }
  // Ascending eigenvalues: the largest is the last column.
  Eigen::MatrixXd U = z.rowwise().reverse();
  info = LAPACKE_dormtr(
      LAPACK_COL_MAJOR, 'L', 'U', 'N', n, wanted, reduced_.data(), n, tau_.data(), U.data(), n);
  check_argument(info, "dormtr");
  return U;
}

void add_product(Op op_a,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 Op op_b,
                 const Eigen::Ref<const Eigen::MatrixXd>& B,
                 Eigen::Ref<Eigen::MatrixXd> C) {
  const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
  const Eigen::Index rows = ta ? A.cols() : A.rows(), depth = ta ? A.rows() : A.cols();
  const Eigen::Index cols = tb ? B.rows() : B.cols();
  if ((tb ? B.cols() : B.rows()) != depth || C.rows() != rows || C.cols() != cols)
    throw std::logic_error("add_product: shapes do not match (bug in locoid)");
  if (C.size() == 0 || depth == 0) return;
  cblas_dgemm(CblasColMajor,
              ta ? CblasTrans : CblasNoTrans,
              tb ? CblasTrans : CblasNoTrans,
              static_cast<int>(rows),
              static_cast<int>(cols),
              static_cast<int>(depth),
              1.0,
              A.data(),
              static_cast<int>(A.outerStride()),
              B.data(),
              static_cast<int>(B.outerStride()),
              1.0,
              C.data(),
              static_cast<int>(C.outerStride()));
}

void add_gram_upper(const Eigen::Ref<const Eigen::MatrixXd>& V,
                    Eigen::Ref<Eigen::MatrixXd> G,
                    Op op) {
  const bool plain = op == Op::kPlain;
  const Eigen::Index n = plain ? V.rows() : V.cols(), depth = plain ? V.cols() : V.rows();
  if (G.rows() != n || G.cols() != n)
    throw std::logic_error("add_gram_upper: shapes do not match (bug in locoid)");
  if (G.size() == 0 || depth == 0) return;
  cblas_dsyrk(CblasColMajor,
              CblasUpper,
              plain ? CblasNoTrans : CblasTrans,
              static_cast<int>(n),
              static_cast<int>(depth),
              1.0,
              V.data(),
              static_cast<int>(V.outerStride()),
              1.0,
              G.data(),
              static_cast<int>(G.outerStride()));
}

}  // namespace locoid::detail
