/// @file
/// A small semidefinite program in CSDP's dual form, solved by CSDP (Debian libsdp-dev,
/// Borchers 1999). The only file that includes CSDP's headers is sdp_solver.cpp.
///
///   minimize  c^T y  subject to  sum_i y_i F_i - F_0 >= 0   (block diagonal, each block PSD)
///
/// Every block is a dense symmetric matrix (CSDP's MATRIX blocks: what the LMI needs). CSDP's
/// primal is max tr(F_0 Z) s.t. tr(F_i Z) = c_i, Z >= 0; its dual is the problem above.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace locoid::detail {

/// One entry (row, col) of a symmetric block; only row <= col is stored (the solver mirrors it).
struct SdpEntry {
  int block = 0;  ///< 0-based block index
  int row = 0, col = 0;
  double value = 0;
};

struct SdpBlock {
  int size = 0;
};

struct SdpProblem {
  std::vector<SdpBlock> blocks;
  Eigen::VectorXd cost;                       ///< c, one entry per variable y_i
  std::vector<std::vector<SdpEntry>> coeffs;  ///< F_i's entries, one list per variable
  std::vector<SdpEntry> constant;             ///< F_0's entries

  /// Adds `value` to F_i(block; row, col) (mirrored: row and col may come in any order).
  void add(int variable, int block, int row, int col, double value);
  /// Adds `value` to F_0(block; row, col).
  void add_constant(int block, int row, int col, double value);
};

struct SdpSolution {
  Eigen::VectorXd y;  ///< the variables (zeros unless the solver returned a point)
  int code = -1;      ///< CSDP's return code: 0 solved, 3 reduced accuracy, others failures
  int iterations = 0;
  double primal_objective = 0, dual_objective = 0;
  bool usable() const { return code == 0 || code == 3; }
};

/// Solves with CSDP's sdp() and its default parameters (the ones initparams() sets without a
/// param.csdp file), printlevel 0, from CSDP's initsoln() starting point. The iteration count is
/// taken from CSDP's per-iteration user_exit() hook. Throws std::invalid_argument on an empty
/// problem, an entry outside its block, or a variable that appears in no block (CSDP would
/// exit() the process).
SdpSolution solve_sdp(const SdpProblem& problem);

/// Human-readable meaning of a CSDP return code ("solved", "primal infeasible", ...).
std::string csdp_status(int code);

}  // namespace locoid::detail
