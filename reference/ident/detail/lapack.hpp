/// @file
/// The one place that calls LAPACK (through LAPACKE) and BLAS (through CBLAS, OpenBLAS here). Every
/// call checks `info`: a negative info is a bug in locoid and throws std::logic_error; a positive
/// one is a numerical outcome and is returned to the caller to report. Eigen's LAPACKE bridge is
/// not used: it drops info.
#pragma once

#include <Eigen/Core>
#include <stdexcept>

namespace locoid::detail {

/// A numerical outcome that leaves no usable result (an SVD that did not converge). identify()
/// turns it into IdentifyStatus::kNumericalFailure; it never leaves the library.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Overwrites A (rows x cols, rows >= cols) by its QR factorization with dgeqrf and returns the
/// cols x cols upper-triangular R (not sign normalized). Not rank revealing.
Eigen::MatrixXd qr_r(Eigen::MatrixXd& A);

/// Folds the rows of B (any count, R.cols() columns) into the upper-triangular R with dtpqrt:
/// afterwards R^T R = R_old^T R_old + B^T B. B is overwritten. `b_upper_rows` is the number of
/// rows of B that form an upper-triangular top (LAPACK's l): 0 for a dense block, R.cols() to
/// merge another triangular factor.
void fold_rows(Eigen::MatrixXd& R, Eigen::MatrixXd& B, Eigen::Index b_upper_rows = 0);

/// fold_rows for a dense B, 64 columns at a time (dtpqrt, then dtpmqrt on the columns to the
/// right), that stops once the part of B still to fold has a Frobenius norm of at most
/// `drop` ||B||_F. That part is orthogonal to every column folded so far, so dropping it changes
/// R^T R by its square, and the data behind R by a backward error of its norm. On rank-deficient
/// rows (noise-free Hankel data: rank 2sm + n of r) the fold then costs O(rows r rank) instead of
/// O(rows r^2). A panel also ends at column `boundary` (0: none), so that the fold can stop there.
/// Returns where the next fold of like rows may stop: one past the last column folded whose
/// diagonal in R exceeds drop ||R||_F (the rank the rows showed), R.cols() where nothing was
/// dropped; any value is safe as `boundary`, since the fold stops only where the rest is small.
Eigen::Index fold_rows_to_rank(Eigen::MatrixXd& R,
                               Eigen::MatrixXd& B,
                               double drop,
                               Eigen::Index boundary = 0);

/// Cholesky G = L L^T (dpotrf, lower) in place, with the reciprocal condition estimate (dpocon).
/// Returns false (G is left partly overwritten) when G is not numerically positive definite.
bool cholesky_lower(Eigen::MatrixXd& G, double& rcond);

/// LAPACK dpocon's reciprocal 1-norm condition estimate of G = L L^T from its Cholesky factor L
/// (lower triangle read) and anorm = ||G||_1: the same Hager-Higham iteration (dlacn2), with plain
/// triangular solves. 0 when anorm is 0 or a solve overflows.
double cholesky_rcond(const Eigen::Ref<const Eigen::MatrixXd>& L, double anorm);

/// 2-norm condition number of the symmetric matrix S (lower triangle read) from its extreme
/// eigenvalues (a tridiagonal form, then dsterf); +inf unless S is positive definite
/// (or when the iteration does not converge).
double spd_condition(const Eigen::Ref<const Eigen::MatrixXd>& S);

/// Thin SVD by dgesdd: A = U diag(sigma) V^T. Only U and sigma are returned (V is not needed).
struct LeftSvd {
  Eigen::MatrixXd U;      ///< rows x min(rows, cols)
  Eigen::VectorXd sigma;  ///< decreasing, min(rows, cols)
};

/// Throws NumericalError if the SVD did not converge (dgesdd info > 0).
LeftSvd left_svd(Eigen::MatrixXd A);

/// Every singular value of a matrix and, on demand, its leading left singular vectors: what
/// PO-MOESP's order choice and Gamma_s need (identify.cpp, stage 2).
class SingularSubspace {
 public:
  virtual ~SingularSubspace() = default;
  /// Decreasing, min(rows, cols).
  virtual const Eigen::VectorXd& sigma() const = 0;
  /// The left singular vectors of sigma(0 .. k-1), rows x k, orthonormal to working precision.
  /// Throws std::logic_error for k outside 1 .. sigma().size(), NumericalError where LAPACK does
  /// not converge.
  virtual Eigen::MatrixXd leading_left_vectors(Eigen::Index k) const = 0;
};

/// The SVD of A in two steps, so that only the left singular vectors that are used get computed
/// (PO-MOESP needs every singular value but only the leading n vectors): A = Q B P^T (dgebrd),
/// every singular value of the bidiagonal B (dbdsqr without vectors: dqds, high relative
/// accuracy), then on demand the leading k left vectors of B (dbdsvdx) mapped back by Q (dormbr).
/// About 3x faster than left_svd for the paper's L32 blocks.
class LeadingSvd : public SingularSubspace {
 public:
  /// Throws NumericalError if dbdsqr does not converge.
  explicit LeadingSvd(Eigen::MatrixXd A);
  const Eigen::VectorXd& sigma() const override { return sigma_; }
  /// Computed by dbdsvdx; where it fails or loses orthogonality (vectors of singular values at
  /// rounding level), by dbdsqr. Throws NumericalError if that does not converge either.
  Eigen::MatrixXd leading_left_vectors(Eigen::Index k) const override;

 private:
  Eigen::MatrixXd reduced_;  // dgebrd's output: B and the Householder vectors of Q and P
  Eigen::VectorXd diagonal_, off_diagonal_, tau_q_, sigma_;
  char uplo_ = 'U';  // B is upper bidiagonal for rows >= cols, lower otherwise
};

/// The same from the eigen-decomposition of the Gram A A^T (rows x rows): dsyrk, the
/// tridiagonal form (dsytrd), every eigenvalue (dsterf), then on demand the k largest
/// eigenvectors (dstemr, MRRR) mapped back (dormtr); sigma_i = sqrt(lambda_i). Forming A A^T
/// squares the spread of the spectrum: sigma_i comes with an absolute error of about
/// eps sigma_1^2 / sigma_i instead of eps sigma_1. That is no loss where A itself came from a
/// Cholesky factor of the data's Gram (identify's gram R factor, whose singular values carry that
/// error already); it is one where A came from a QR of the data (noise-free data, where the
/// trailing singular values at 1e-14 sigma_1 decide the order). Faster than LeadingSvd on L32
/// (480 x 540 on the SLICOT case: about 9 against 16 ms, one BLAS thread): dsytrd of the 480 x 480
/// Gram does a third of dgebrd's slow, level-2 flops.
class GramLeadingSvd : public SingularSubspace {
 public:
  /// Throws NumericalError if dsterf does not converge.
  explicit GramLeadingSvd(const Eigen::Ref<const Eigen::MatrixXd>& A);
  const Eigen::VectorXd& sigma() const override { return sigma_; }
  /// By dstemr; where it fails, every eigenvector of the tridiagonal by dsteqr. Throws
  /// NumericalError if that does not converge either.
  Eigen::MatrixXd leading_left_vectors(Eigen::Index k) const override;

 private:
  Eigen::MatrixXd reduced_;  // dsytrd's output: T and the Householder vectors of Q (upper)
  Eigen::VectorXd diagonal_, off_diagonal_, tau_, sigma_;
};

/// Whether a product operand is used as stored or transposed.
enum class Op { kPlain, kTransposed };

/// C += op(A) op(B) by dgemm. The products of long, thin blocks (lagged correlations, the
/// stacked output-regression Gram) go to the BLAS: its kernels use the machine's widest vectors,
/// while Eigen is compiled for the baseline x86-64 instruction set.
void add_product(Op op_a,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 Op op_b,
                 const Eigen::Ref<const Eigen::MatrixXd>& B,
                 Eigen::Ref<Eigen::MatrixXd> C);

/// The upper triangle of G += V^T V by dsyrk (the lower triangle is not touched); with
/// Op::kPlain, G += V V^T.
void add_gram_upper(const Eigen::Ref<const Eigen::MatrixXd>& V,
                    Eigen::Ref<Eigen::MatrixXd> G,
                    Op op = Op::kTransposed);

}  // namespace locoid::detail
