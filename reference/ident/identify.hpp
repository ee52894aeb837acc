/// @file
/// Multi-dataset PO-MOESP (Verhaegen 1994; Suleiman et al., sections III-A to III-C): one LTI model
/// identified from several experiments, each keeping its own initial state.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "reference/enum_names.hpp"
#include "reference/ident/communicator.hpp"
#include "reference/ident/r_factor.hpp"
#include "reference/ident/stability.hpp"
#include "reference/ident/state_space.hpp"

namespace locoid {

/// How the order n is chosen from the singular values of L32 (see order_selection.hpp).
enum class OrderRule {
  kNoiseFloor,  ///< default: numerical rank on exact data, else Gavish-Donoho threshold
  kLargestGap,  ///< SLICOT's rule (IB01AD with TOL < 0): the largest gap in log10(sigma)
  kValidation,  ///< simulation fit on held-out data (order_validation.hpp)
};
/// The one spelling of each rule: to_string, --order-rule, the model file's order_rule, JSON.
constexpr std::array<EnumName<OrderRule>, 3> enum_names(OrderRule) {
  return {{{OrderRule::kNoiseFloor, "noise-floor"},
           {OrderRule::kLargestGap, "largest-gap"},
           {OrderRule::kValidation, "validation"}}};
}

/// How B and D are estimated once A and C are known.
enum class BdMethod {
  kJointLeastSquares,  ///< default: y_j = C A^t x0_j + conv(C A^k B, u_j) + D u_j over all j
  kEq11,  ///< the paper's eq. (11): U_n-perp^T [L31 L32 L41] = U_n-perp^T H [L21 L22 L11]
};
/// The one spelling of each method: to_string, --bd, the model file's bd_method, JSON.
constexpr std::array<EnumName<BdMethod>, 2> enum_names(BdMethod) {
  return {{{BdMethod::kJointLeastSquares, "ls"}, {BdMethod::kEq11, "eq11"}}};
}

/// How each experiment's initial state is estimated.
enum class X0Method {
  kLeastSquares,  ///< default: least squares over the whole record
  kEq16,          ///< the paper's eq. (16): pseudo-inverse on the first s samples
};
/// The one spelling of each method: to_string, --x0, the model file's x0_method, JSON.
constexpr std::array<EnumName<X0Method>, 2> enum_names(X0Method) {
  return {{{X0Method::kLeastSquares, "ls"}, {X0Method::kEq16, "eq16"}}};
}

struct IdentifyOptions {
  Eigen::Index block_rows = 0;  ///< s; 0 chooses s = max(2 n_max, ...) (see block_rows_default)
  Eigen::Index order = 0;       ///< n; 0 chooses n automatically with order_rule
  OrderRule order_rule = OrderRule::kNoiseFloor;
  bool feedthrough = true;  ///< false fixes D = 0
  BdMethod bd = BdMethod::kJointLeastSquares;
  X0Method x0 = X0Method::kLeastSquares;
  bool remove_operating_point = false;  ///< subtract per-channel means (over all experiments)
  RFactorStrategy rfactor = RFactorStrategy::kAuto;  ///< gram, falling back to stream
  /// Stability enforcement (docs/stability.md). kAuto: lmi when m >= 1, none when m = 0 (the
  /// output-only model of eq. 20 is not stabilized). Every method leaves an A with
  /// rho(A) <= 1 - stability_margin unchanged; whenever A changes, B, D and x0 are re-estimated.
  StabilityMethod stability = StabilityMethod::kAuto;
  double stability_margin = 1e-3;  ///< enforced models get rho(A) <= 1 - margin (pad: rho < 1)
  /// Worker threads for the R factor (the experiments' correlations for gram, the windows for
  /// stream) and the experiments' B/D Gram matrices. BLAS threads are separate
  /// (OPENBLAS_NUM_THREADS). Results agree to rounding for any thread count.
  int threads = 1;
  /// Samples read (and held) at a time by every stage that touches the data (docs/scale.md):
  /// memory is O(r^2 + r chunk_samples + model) whatever N is. Results agree to rounding for
  /// any chunk length.
  Eigen::Index chunk_samples = kDefaultChunkSamples;
};

/// Outcome of an identification. Numerical trouble is reported in IdentifyResult::status and
/// message, never thrown.
enum class IdentifyStatus {
  kSuccess,
  kNotPersistentlyExciting,  ///< the inputs' Hankel rows are (numerically) rank deficient
  kIllConditioned,           ///< a least-squares step had condition number above 1e12
  kStabilityNotEnforced,     ///< the stability step failed (solver failure, rho still >= 1)
  kNumericalFailure,         ///< an SVD did not converge: no model (n = 0, all matrices empty)
  kUnstable,                 ///< an output-only model (m = 0, no enforcement asked) with rho(A) > 1
};
/// The one spelling of each status: to_string, the model file's status, results.json.
constexpr std::array<EnumName<IdentifyStatus>, 6> enum_names(IdentifyStatus) {
  return {{{IdentifyStatus::kSuccess, "success"},
           {IdentifyStatus::kNotPersistentlyExciting, "not_persistently_exciting"},
           {IdentifyStatus::kIllConditioned, "ill_conditioned"},
           {IdentifyStatus::kStabilityNotEnforced, "stability_not_enforced"},
           {IdentifyStatus::kNumericalFailure, "numerical_failure"},
           {IdentifyStatus::kUnstable, "unstable"}}};
}

/// Condition number estimates (2-norm) of each least-squares step.
struct ConditionEstimates {
  double ac = 0;  ///< Gamma_s(1:(s-1)p, :), the shift-invariance regressor
  double bd = 0;  ///< the B/D regressor after eliminating x0 (or eq. 11's regressor)
  double x0 = 0;  ///< the worst per-experiment x0 regressor
};

/// Wall time of each stage, in seconds.
struct StageTimes {
  double hankel = 0, rfactor = 0, svd = 0, ac = 0, bd = 0, x0 = 0, stability = 0, total = 0;
};

struct IdentifyResult {
  StateSpaceModel model;            ///< unique only up to a similarity transform
  std::vector<Eigen::VectorXd> x0;  ///< one initial state per experiment, in input order
  Eigen::VectorXd singular_values;  ///< of L32, in decreasing order
  Eigen::Index order = 0;           ///< the n used
  Eigen::Index block_rows = 0;      ///< the s used
  OperatingPoint operating_point;
  ConditionEstimates condition;
  StageTimes seconds;
  RFactorStrategy rfactor_used = RFactorStrategy::kDenseQr;
  std::string rfactor_note;   ///< why auto/gram fell back to stream; empty otherwise
  StabilityReport stability;  ///< method, solver, status, iterations, rho and fit before/after
  IdentifyStatus status = IdentifyStatus::kSuccess;
  std::string message;  ///< why, whenever status != kSuccess
  /// What a user should know even on success, one line each without the "identify: " prefix
  /// (locoid identify prints them on stderr): the stability step changed the estimate, the order
  /// rule fell back to another.
  std::vector<std::string> warnings;
  /// With OrderRule::kValidation and order 0: the held-out fit in percent of each order n (entry
  /// n - 1; order_validation.hpp); empty otherwise.
  Eigen::VectorXd validation_fit;
};

/// Identifies one model from all experiments (u: m x N_j, y: p x N_j).
/// m = 0 gives the output-only model of the paper's eq. (20), z_t = A z_{t-1}, y_t = C z_t + v_t,
/// from the row space [Y_p; Y_f], with one z0 per record (B and D are n x 0 and p x 0).
/// Throws std::invalid_argument (message: which experiment, expected, got, hint) when:
/// the experiments disagree in m or p; any value is NaN or Inf; p = 0; some N_j < 2s; the
/// Hankel columns K = sum_j (N_j - 2s + 1) < 2s(m+p); n >= s; eq. (11) is asked with m = 0; or
/// the stability margin is outside [0, 1).
IdentifyResult identify(std::span<const Experiment> experiments, const IdentifyOptions& options);

/// The same, reading the data from `source` options.chunk_samples at a time, so that a file far
/// larger than memory can be identified (io::DatasetReader). The source promises consistent m, p
/// and finite values (it throws from read() otherwise). OrderRule::kValidation with order 0 reads
/// the whole data into memory (its folds are whole experiments); every other option does not.
IdentifyResult identify(const SampleSource& source, const IdentifyOptions& options);

/// The same on the ranks of `comm` (communicator.hpp; `mpirun -np P locoid identify`, docs/
/// scale.md): every rank calls it with the same source and options and reads only its share of
/// the samples (the Hankel windows split by count for the R factor, whole experiments for B, D,
/// x0 and the fit check); rank 0 combines the O(r^2) sums and factors, runs the SVD, A/C and
/// stability stages, and its result is the model, equal to the one-process result up to rounding.
/// The other ranks' results are incomplete (the model, but only their own experiments' x0, no
/// singular values or stability report) and meant to be dropped. With more than one rank, the
/// validation order rule (order 0) throws std::invalid_argument: it holds the whole data in one
/// process.
IdentifyResult identify(const SampleSource& source,
                        const IdentifyOptions& options,
                        Communicator& comm);

/// The block rows used when options.block_rows == 0: s = 2n for a fixed order, otherwise the
/// largest s <= 20 that the data allows (each N_j >= 2s and K >= 2s(m+p)).
Eigen::Index block_rows_default(std::span<const Experiment> experiments, Eigen::Index order);
Eigen::Index block_rows_default(const SampleSource& source, Eigen::Index order);

inline const char* to_string(IdentifyStatus status) { return enum_name(status); }
inline const char* to_string(OrderRule rule) { return enum_name(rule); }
inline const char* to_string(BdMethod method) { return enum_name(method); }
inline const char* to_string(X0Method method) { return enum_name(method); }

}  // namespace locoid
