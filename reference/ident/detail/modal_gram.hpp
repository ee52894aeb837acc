/// @file
/// The W parts of the output regression's Gram (regression_sums.hpp) in A's eigenvector basis.
/// With A = V diag(lambda) V^{-1}, x0~ = V^{-1} x0, B~ = V^{-1} B and C~ = C V,
///   C A^t x0 = sum_i c~_i lambda_i^t x0~_i,   C dx_t/dvecB vec B = sum_{i,b} c~_i xi_bi(t) B~_ib,
///   xi_bi(t + 1) = lambda_i xi_bi(t) + u_b(t),   xi_bi(0) = 0,
/// so the modal regressor's column (type, i) is c~_i z(t) for one scalar sequence z: the w = n +
/// nm sequences of a sample replace the n x w matrix W_t, and
///   sum W~^H C~^H C~ W~ = (C~^H C~)_{i j} sum_t conj(z_(.,i)(t)) z_(.,j)(t)
/// is one Gram per block of samples of the real rows of z: a real lambda's z is real, and the
/// two members of a complex pair have conjugate z (u is real), so one member's real and imaginary
/// parts carry both: w real rows, w^2 flops per sample against the structured recursion's
/// min(p, n) w^2 + O(T n w) (output_gram.cpp; on the SLICOT case BM_bd_x0 takes 3.4 ms against
/// the structured recursion's 13.5). The sums are
/// mapped back by J = I_{1+m} kron V^{-1}: sum W^T ... W = J^H (modal sums) J.
///
/// Rounding: the modal sums carry N eps relative errors as the structured ones do, and the map
/// back multiplies them by up to cond(V)^2. Measured against the Gram of the folded rows (400
/// random models, A made non-normal by a random similarity, N = 1000, n 2-15), the largest
/// relative errors per half decade of cond(V) were, modal against structured: 7e-15 / 2e-15 at
/// 1, 5e-14 / 5e-15 at 10, 3e-13 / 2e-13 at 100, 1e-10 / 1e-11 at 1000 (the structured recursion
/// degrades too: non-normal A^t grows before it decays). cond(V) is 2 to 4 for the SLICOT case's
/// identified A, 2 to 4 for the sub-models learnt from the Bandai walks of ../shared/data, and 3
/// to 13 for the seven models of the paper's benchmark workload.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "reference/ident/detail/regression_sums.hpp"
#include "reference/ident/sample_source.hpp"

namespace locoid::detail {

/// Largest 2-norm condition number of the unit-column eigenvector matrix V for which the modal
/// recursion is used: up to 100 it was as accurate as the structured recursion (3e-13 against
/// 2e-13, above), a digit of the normal equations' 10-digit budget at most (input_matrices.cpp);
/// at 1000 it lost a digit more than the structured one.
constexpr double kModalMaxCondition = 100;

/// Which real rows carry sequence i: a real lambda's sequences are real, and the two members of
/// a complex pair (conjugate eigenvectors) have conjugate sequences for a real input, so only one
/// member of each pair, its real and imaginary parts, is recursed.
struct RealRows {
  std::vector<Eigen::Index> representatives;  ///< the indices recursed
  std::vector<Eigen::Index> re, im;  ///< per index: its representative's rows (im -1: real)
  std::vector<double> sign;          ///< -1: the conjugate of its representative
  Eigen::Index count = 0;            ///< rows per type of sequence (n for exact pairs)
};

/// The modal recursion for one (A, C): everything that depends on the model only (A's
/// eigenvectors, C V, the real rows, the map back) is computed once, then sums() per experiment.
class ModalRecursion {
 public:
  /// nullopt where A has no eigenvector basis with cond(V) <= kModalMaxCondition (a defective or
  /// nearly defective A: repeated poles, Jordan blocks) or the eigen-decomposition failed.
  static std::optional<ModalRecursion> of(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);
  double eigenvector_condition() const { return condition_; }
  /// Every sum of experiment `experiment` (WD, uu, yu only with_d), read chunk_samples at a time.
  RegressionSums sums(const SampleSource& source,
                      std::size_t experiment,
                      Eigen::Index chunk_samples,
                      bool with_d) const;

 private:
  ModalRecursion() = default;
  Eigen::ArrayXcd lambda_;      // the representatives' eigenvalues
  Eigen::MatrixXcd C_modal_;    // C~ = C V
  Eigen::MatrixXcd weights_;    // C~^H C~
  Eigen::MatrixXcd V_inverse_;  // J's block
  RealRows rows_;
  Eigen::MatrixXd h_basis_;  // p x rows: h = C~^H y as real rows (Re c~_r, -Im c~_r)
  double condition_ = 0;     // cond_2(V), V with unit columns
};

}  // namespace locoid::detail
