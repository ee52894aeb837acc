/// @file
/// Guaranteed-stable A from the extended observability matrix (../shared/DESIGN.md 2.3, Suleiman et
/// al. section III-D; docs/stability.md gives the exact programs). Every method works on Gamma_s (s
/// p x n): Gamma_up = Gamma_s(1:(s-1)p, :), Gamma_down = Gamma_s(p+1:sp, :), and the unconstrained
/// estimate solves Gamma_up A = Gamma_down in least squares.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "reference/enum_names.hpp"

namespace locoid {

enum class StabilityMethod {
  kAuto,  ///< default: kLmi for input-output models, kNone for output-only ones (m = 0)
  kNone,  ///< keep the least-squares A, stable or not
  kLmi,   ///< Lacy and Bernstein (2003): LMI P - A P A^T >= delta I via X = A P, solved by CSDP
  kConstraintGeneration,  ///< Siddiqi, Boots and Gordon (2007): LS with cuts u^T A v <= 1 - margin
  kPad,                   ///< Maciejowski (1995): A = Gamma^+ [Gamma_down; 0]
};
/// The one spelling of each method: to_string, --stability, the model file, results.json.
constexpr std::array<EnumName<StabilityMethod>, 5> enum_names(StabilityMethod) {
  return {{{StabilityMethod::kAuto, "auto"},
           {StabilityMethod::kNone, "none"},
           {StabilityMethod::kLmi, "lmi"},
           {StabilityMethod::kConstraintGeneration, "cg"},
           {StabilityMethod::kPad, "pad"}}};
}

/// What the stability step did. Filled for every method (kNone included).
struct StabilityReport {
  StabilityMethod method = StabilityMethod::kNone;  ///< the method asked for (kAuto resolved)
  bool already_stable = false;                      ///< rho(A_ls) <= 1 - margin: A left unchanged
  bool changed = false;                             ///< A differs from the least-squares A
  bool success = true;  ///< false if the solver failed or rho_after >= 1
  std::string solver;   ///< "CSDP 6.2 (Debian libsdp-dev)" (lmi), "Lawson-Hanson least distance
                        ///< (exact QP)" (cg), "closed form" (pad) or "" when nothing ran
  std::string solver_status;  ///< CSDP's return code in words (lmi), "solved" or "not solved" (cg)
  int solver_code = 0;        ///< CSDP's return code (lmi), else 0
  int iterations = 0;  ///< interior-point iterations (lmi), active-set changes summed over cg's QPs
  int cuts = 0;        ///< cg: linear cuts added
  double margin = 0;   ///< the asked-for margin: rho(A) <= 1 - margin
  double rho_before = 0, rho_after = 0;  ///< spectral radius of A_ls and of the returned A
  double residual_before = 0, residual_after = 0;  ///< ||Gamma_up A - Gamma_down||_F
  double residual_increase = 0;                    ///< (after - before) / before (0 when unchanged)
  double fit_before = 0, fit_after = 0;  ///< relative output error ||y - y_sim||_F / ||y||_F
  double fit_increase = 0;               ///< (after - before) / before (filled by identify())
  std::string message;                   ///< what happened, in words
};

/// The stable A for `method` (kAuto is not accepted here; identify() resolves it), with the
/// report's method, solver, rho and residual fields filled (not the fit fields).
/// Gamma: s p x n with full column rank, p: outputs, A_ls: the least-squares A (n x n),
/// margin in [0, 1). A stable A_ls (rho <= 1 - margin) is returned unchanged by every method.
/// lmi and cg work in the orthonormal basis of Gamma's columns and map back, so their result
/// depends only on range(Gamma) up to similarity; pad is similarity invariant by construction.
/// Throws std::invalid_argument on a bad margin, shape or method.
struct StableA {
  Eigen::MatrixXd A;
  StabilityReport report;
};
StableA enforce_stability(const Eigen::Ref<const Eigen::MatrixXd>& Gamma,
                          Eigen::Index p,
                          const Eigen::Ref<const Eigen::MatrixXd>& A_ls,
                          StabilityMethod method,
                          double margin);

/// (after - before) / before; +inf when before = 0 < after, 0 when both are 0.
double relative_increase(double before, double after);

inline const char* to_string(StabilityMethod method) { return enum_name(method); }

}  // namespace locoid
