/// @file
/// B and D (and, for the joint method, every experiment's x0) once A and C are known.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid {

struct InputMatrices {
  Eigen::MatrixXd B, D;
  std::vector<Eigen::VectorXd> x0;  ///< joint method only: one per experiment
  double condition_bd = 0;          ///< of the B/D regressor (after eliminating x0)
  double condition_x0 = 0;          ///< worst per-experiment x0 block
};

/// Joint least squares over all experiments of
///   y_j(t) = C A^t x0_j + sum_{k<t} C A^{t-1-k} B u_j(k) + D u_j(t)
/// with B, D shared and one x0_j each. Each experiment is QR-compressed with its x0 columns first;
/// the rows below them involve only (B, D) and are stacked over experiments and solved, then each
/// x0_j is back-substituted. This is exactly the full least-squares solution. D = 0 if
/// !feedthrough. `threads` > 1 builds the experiments' Gram matrices in parallel.
InputMatrices input_matrices_joint(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                   const Eigen::Ref<const Eigen::MatrixXd>& C,
                                   std::span<const Experiment> experiments,
                                   bool feedthrough,
                                   int threads = 1);
/// The same, reading the experiments from `source` chunk_samples at a time: memory O(q^2 per
/// experiment + (m+p) chunk) whatever the records' lengths (q = n + nm + pm + 1).
/// With several ranks (communicator.hpp) each compresses its owned_experiments(); their
/// x0-eliminated normal equations (nb x nb) are summed on rank 0, or their [R_bb r_b] factors
/// merged by combine_triangular; rank 0 solves for B, D and broadcasts them; each rank solves
/// for its experiments' x0, gathered on rank 0. B, D are the same on every rank; x0 and
/// condition_x0 are complete on rank 0 only (the other ranks have their own experiments' x0).
InputMatrices input_matrices_joint(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                   const Eigen::Ref<const Eigen::MatrixXd>& C,
                                   const SampleSource& source,
                                   bool feedthrough,
                                   int threads,
                                   Eigen::Index chunk_samples,
                                   Communicator& comm);

/// The paper's eq. (11) (Suleiman et al., after Verhaegen's PO-MOESP): with L the R factor (row
/// and column blocks U_f, U_p, Y_p, Y_f of sizes sm, sm, sp, sp; L_ij block i, j) and U2 an
/// orthonormal basis of the complement of Gamma_s = [C; CA; ...; CA^{s-1}] (s p x (s p - n)),
///   U2^T [L31 L32 L41] = U2^T H_s [L21 L22 L11],  H_s the block-Toeplitz matrix of D, CB, CAB...
/// H_s is linear in [D; B]; the equation is solved for [D; B] by least squares (Frobenius norm of
/// the residual). D = 0 if !feedthrough. x0 is left empty.
InputMatrices input_matrices_eq11(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& C,
                                  const Eigen::Ref<const Eigen::MatrixXd>& L,
                                  Eigen::Index s,
                                  bool feedthrough);

}  // namespace locoid
