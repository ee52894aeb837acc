/// @file
/// Benchmark-only call of SLICOT's multi-experiment MOESP (Debian libslicot 5.0, Fortran, no
/// header): IB01AD (R factor, sequential BATCH = F/I/L, CONCT = N) + IB01BD (METH = M, JOB = A,
/// JOBCK = N: A, B, C, D) + IB01CD (JOBX0 = X, COMUSE = U: one x0 per experiment).
/// It exists so that the benchmark suite can time SLICOT in the same run as locoid; it is not a
/// suite adapter (no file I/O, no order selection, no fallback from ALG = C to ALG = Q).
/// See /work/shared/notes/SLICOT.md for the facts behind the calling sequence and workspaces.
/// Not thread safe: IB01AD 5.0 keeps its sequential state in Fortran SAVE variables.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::bench {

/// IB01AD's data compression: 'Q' (QR, MB04OD folds for later blocks) or 'C' (Cholesky of the
/// correlation matrix; fails with INFO = 1 on exact multi-experiment data).
enum class SlicotAlgorithm { kQr, kCholesky };

struct SlicotResult {
  StateSpaceModel model;
  std::vector<Eigen::VectorXd> x0;  ///< one per experiment (empty if the x0 step did not run)
  int info = 0;                     ///< first non-zero INFO, 0 on success
  std::string message;              ///< which routine failed and why, empty on success
  double rfactor_seconds = 0, system_seconds = 0, x0_seconds = 0;  ///< IB01AD, IB01BD, IB01CD

  bool ok() const { return info == 0; }
};

/// SLICOT's MOESP of order n with s block rows over all experiments (u: m x N_j, y: p x N_j;
/// m = 0 allowed). Never throws on a SLICOT failure: info/message say what happened (an illegal
/// argument comes back as info < 0 through this file's own xerbla_). Throws std::invalid_argument
/// on an empty span or 0 < n < s violated.
SlicotResult slicot_moesp(std::span<const Experiment> experiments,
                          Eigen::Index n,
                          Eigen::Index s,
                          SlicotAlgorithm algorithm);

const char* to_string(SlicotAlgorithm algorithm);

}  // namespace locoid::bench
