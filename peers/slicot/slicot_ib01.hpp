/// @file
/// SLICOT's multi-experiment subspace identification (Debian libslicot 5.0, Fortran, no header):
/// IB01AD (R factor, sequential BATCH = F/I/L, CONCT = N) + IB01BD (JOB = A, JOBCK = N: A, B, C,
/// D) + IB01CD (JOBX0 = X, COMUSE = U: one x0 per experiment), with the METH pair of SlicotMethod.
/// The benchmarks time it beside locoid; the suite's built-in `slicot` implementation
/// (slicot_identify.hpp) scores it beside the reference. No fallback from ALG = C to ALG = Q.
/// See ../shared/notes/SLICOT.md for the facts behind the calling sequence and workspaces.
/// Not thread safe: IB01AD 5.0 keeps its sequential state in Fortran SAVE variables.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "reference/enum_names.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid::slicot {

/// IB01AD's data compression: 'Q' (QR, MB04OD folds for later blocks) or 'C' (Cholesky of the
/// correlation matrix; fails with INFO = 1 on exact multi-experiment data).
enum class SlicotAlgorithm { kQr, kCholesky };
/// IB01AD's METH letter of each algorithm (also the benchmarks' labels).
constexpr std::array<EnumName<SlicotAlgorithm>, 2> enum_names(SlicotAlgorithm) {
  return {{{SlicotAlgorithm::kQr, "Q"}, {SlicotAlgorithm::kCholesky, "C"}}};
}

/// Which subspace method: the METH arguments of IB01AD and IB01BD.
enum class SlicotMethod {
  kCombined,  ///< IB01AD METH = M, JOBD = N; IB01BD METH = C (A, C by MOESP; B, D by N4SID):
              ///< SLICOT's published DaISy runs (TIB01BD.f forces IB01AD's METH = M, JOBD = N;
              ///< IB01AD METH = N, as octave's moen4 calls it, gives the same model on the CD
              ///< player: equal fit to 6 digits, 7.5e-9 Markov difference to the published one)
  kMoesp,     ///< IB01AD METH = M, JOBD = M; IB01BD METH = M (B, D from R_1c, R_2c)
  kN4sid,     ///< IB01AD METH = N; IB01BD METH = N
};

/// IB01BD's METH letter of each method.
constexpr std::array<EnumName<SlicotMethod>, 3> enum_names(SlicotMethod) {
  return {
      {{SlicotMethod::kCombined, "C"}, {SlicotMethod::kMoesp, "M"}, {SlicotMethod::kN4sid, "N"}}};
}

/// info when n = 0 was asked and IB01AD's estimate is not in 0 < n < s.
inline constexpr int kUnusableOrder = 1000;

struct SlicotResult {
  StateSpaceModel model;
  std::vector<Eigen::VectorXd> x0;  ///< one per experiment (empty if the x0 step did not run)
  Eigen::VectorXd singular_values;  ///< IB01AD's SV (l s values), empty if IB01AD failed
  Eigen::Index order = 0;           ///< the n used (IB01AD's estimate when n = 0 was asked)
  int info = 0;                     ///< first non-zero INFO, kUnusableOrder, or 0 on success
  std::string message;              ///< which routine failed and why, empty on success
  double rfactor_seconds = 0, system_seconds = 0, x0_seconds = 0;  ///< IB01AD, IB01BD, IB01CD

  bool ok() const { return info == 0; }
};

/// SLICOT's identification by `method` of order n with s block rows over all experiments
/// (u: m x N_j, y: p x N_j; m = 0 allowed). n = 0 takes IB01AD's own estimate with TOL = -1 (the
/// largest gap in the log10 singular values: SLICOT's rule, OrderRule::kLargestGap in the
/// reference). Never throws on a SLICOT failure: info/message say what happened (an illegal
/// argument comes back as info < 0 through this file's own xerbla_). Throws std::invalid_argument
/// on an empty span, experiments that disagree in m or p, s < 2, or n >= s.
SlicotResult slicot_ib01(std::span<const Experiment> experiments,
                         Eigen::Index n,
                         Eigen::Index s,
                         SlicotAlgorithm algorithm,
                         SlicotMethod method);

inline const char* to_string(SlicotAlgorithm algorithm) { return enum_name(algorithm); }
/// "C", "M" or "N": IB01BD's METH.
inline const char* to_string(SlicotMethod method) { return enum_name(method); }

}  // namespace locoid::slicot
