#include "reference/ident/identify.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "reference/ident/identify_checks.hpp"
#include "reference/ident/initial_state.hpp"
#include "reference/ident/input_matrices.hpp"
#include "reference/ident/lapack.hpp"
#include "reference/ident/least_squares.hpp"
#include "reference/ident/order_selection.hpp"
#include "reference/ident/stopwatch.hpp"

namespace locoid {
namespace {

// The automatic block rows stop here: s = 20 resolves orders up to 19 and keeps the R factor of
// the (m, p) = (3, 24) chains at r = 1080 rows.
constexpr Eigen::Index kMaxDefaultBlockRows = 20;
// Input Hankel rows whose R-factor diagonal falls below this fraction of the largest are
// numerically dependent: the input is not persistently exciting of order 2s.
constexpr double kExcitationTolerance = 1e-10;
// A least-squares step with a worse 2-norm condition number loses more than 4 of 16 digits.
constexpr double kConditionLimit = 1e12;

Eigen::Index largest_block_rows(std::span<const Experiment> experiments) {
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  for (Eigen::Index s = kMaxDefaultBlockRows; s >= 2; --s) {
    Eigen::Index K = 0;
    bool long_enough = true;
    for (const Experiment& e : experiments) {
      long_enough = long_enough && e.samples() >= 2 * s;
      K += std::max<Eigen::Index>(e.samples() - 2 * s + 1, 0);
    }
    if (long_enough && K >= 2 * s * (m + p)) return s;
  }
  return 2;
}

struct Centered {
  std::vector<Experiment> experiments;
  OperatingPoint operating_point;
};

// Per-channel means over all samples of all experiments, removed from a copy of the data.
Centered remove_means(std::span<const Experiment> experiments) {
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  Eigen::VectorXd u_sum = Eigen::VectorXd::Zero(m), y_sum = Eigen::VectorXd::Zero(p);
  double samples = 0;
  for (const Experiment& e : experiments) {
    u_sum += e.u.rowwise().sum();
    y_sum += e.y.rowwise().sum();
    samples += static_cast<double>(e.samples());
  }
  Centered out{{}, {u_sum / samples, y_sum / samples}};
  for (const Experiment& e : experiments)
    out.experiments.push_back(
        {e.u.colwise() - out.operating_point.u_mean, e.y.colwise() - out.operating_point.y_mean});
  return out;
}

// Numerical rank of the input block [U_f; U_p]: its R factor is L's leading 2sm x 2sm corner.
Eigen::Index input_rank(const Eigen::MatrixXd& L, Eigen::Index input_rows) {
  const Eigen::VectorXd d = L.diagonal().head(input_rows);
  const double largest = d.maxCoeff();
  return (d.array() > kExcitationTolerance * largest).count();
}

bool model_finite(const IdentifyResult& r) {
  bool finite = r.model.A.allFinite() && r.model.B.allFinite() && r.model.C.allFinite() &&
                r.model.D.allFinite();
  for (const Eigen::VectorXd& x0 : r.x0) finite = finite && x0.allFinite();
  return finite;
}

void flag(IdentifyResult& r, IdentifyStatus status, const std::string& message) {
  if (r.status != IdentifyStatus::kSuccess) {
    r.message += "; " + message;
    return;
  }
  r.status = status;
  r.message = message;
}

}  // namespace

Eigen::Index block_rows_default(std::span<const Experiment> experiments, Eigen::Index order) {
  const Eigen::Index allowed = largest_block_rows(experiments);
  if (order > 0)
    return std::min(std::max<Eigen::Index>(2 * order, 2), std::max(allowed, order + 1));
  return allowed;
}

IdentifyResult identify(std::span<const Experiment> experiments, const IdentifyOptions& options) {
  detail::Stopwatch total, clock;
  detail::check_experiments(experiments);
  const Eigen::Index s =
      options.block_rows > 0 ? options.block_rows : block_rows_default(experiments, options.order);
  if (options.block_rows < 0)
    throw std::invalid_argument("identify: expected block rows s >= 2 (or 0 = automatic), got " +
                                std::to_string(options.block_rows));
  detail::check_dimensions(experiments, s, options.order);

  IdentifyResult result;
  result.block_rows = s;
  Centered centered;
  if (options.remove_operating_point) {
    centered = remove_means(experiments);
    experiments = centered.experiments;
    result.operating_point = centered.operating_point;
  }
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();

  // Stage 1: [U_f; U_p; Y_p; Y_f] = L Q^T (DESIGN.md 2.1).
  const RFactor rf = r_factor(experiments, s, options.rfactor);
  result.rfactor_used = rf.used;
  result.seconds.hankel = rf.hankel_seconds;
  result.seconds.rfactor = rf.factor_seconds;
  clock.lap();
  const Eigen::MatrixXd& L = rf.L;
  const Eigen::Index rank = input_rank(L, 2 * s * m);
  if (rank < 2 * s * m)
    flag(result,
         IdentifyStatus::kNotPersistentlyExciting,
         "input not persistently exciting of order 2s = " + std::to_string(2 * s) +
             " (the input Hankel rows have numerical rank " + std::to_string(rank) + " of " +
             std::to_string(2 * s * m) + "; hint: a richer input or fewer block rows)");

  // Stage 2: SVD of L32, the part of Y_f explained by the past [U_p; Y_p] beyond U_f.
  const Eigen::Index yf = 2 * s * m + s * p;
  const detail::LeftSvd svd = detail::left_svd(L.block(yf, s * m, s * p, s * (m + p)));
  result.singular_values = svd.sigma;
  result.order = options.order > 0
                     ? options.order
                     : choose_order(svd.sigma, s * p, s * (m + p), s - 1, options.order_rule);
  const Eigen::Index n = result.order;
  result.seconds.svd = clock.lap();

  // Stage 3: Gamma_s = U_n S_n^{1/2}; C = Gamma_s(1:p, :); A from the shift invariance
  // Gamma_s(1:(s-1)p, :) A = Gamma_s(p+1:sp, :).
  const Eigen::MatrixXd Gamma = svd.U.leftCols(n) * svd.sigma.head(n).cwiseSqrt().asDiagonal();
  const detail::LeastSquares shift =
      detail::solve_least_squares(Gamma.topRows((s - 1) * p), Gamma.bottomRows((s - 1) * p));
  result.model.A = shift.solution;
  result.model.C = Gamma.topRows(p);
  result.condition.ac = shift.condition;
  result.seconds.ac = clock.lap();

  // Stage 4: B, D (and x0) for the estimated A, C.
  InputMatrices bd;
  if (options.bd == BdMethod::kJointLeastSquares) {
    bd = input_matrices_joint(result.model.A, result.model.C, experiments, options.feedthrough);
  } else {
    bd = input_matrices_eq11(result.model.A,
                             result.model.C,
                             svd.U.rightCols(s * p - n),
                             L.topLeftCorner(s * m, s * m),
                             L.block(yf, 0, s * p, s * m),
                             s,
                             options.feedthrough);
  }
  result.model.B = bd.B;
  result.model.D = bd.D;
  result.condition.bd = bd.condition_bd;
  result.seconds.bd = clock.lap();

  // Stage 5: x0 of each experiment. The joint method already has them unless eq. (16) is asked.
  if (options.bd == BdMethod::kJointLeastSquares && options.x0 == X0Method::kLeastSquares) {
    result.x0 = std::move(bd.x0);
    result.condition.x0 = bd.condition_x0;
  } else {
    for (const Experiment& e : experiments) {
      const InitialState x0 = options.x0 == X0Method::kEq16
                                  ? initial_state_eq16(result.model, e, s)
                                  : initial_state_least_squares(result.model, e);
      result.x0.push_back(x0.x0);
      result.condition.x0 = std::max(result.condition.x0, x0.condition);
    }
  }
  result.seconds.x0 = clock.lap();

  const double worst = std::max({result.condition.ac, result.condition.bd, result.condition.x0});
  if (!(worst <= kConditionLimit))
    flag(result,
         IdentifyStatus::kIllConditioned,
         "a least-squares step is ill conditioned (condition numbers: A/C " +
             std::to_string(result.condition.ac) + ", B/D " + std::to_string(result.condition.bd) +
             ", x0 " + std::to_string(result.condition.x0) + ")");
  if (!model_finite(result)) {
    // Never hand out NaN or Inf: the model is replaced by zeros of the right shape.
    result.model = {Eigen::MatrixXd::Zero(n, n),
                    Eigen::MatrixXd::Zero(n, m),
                    Eigen::MatrixXd::Zero(p, n),
                    Eigen::MatrixXd::Zero(p, m)};
    for (Eigen::VectorXd& x0 : result.x0) x0.setZero();
    flag(result,
         IdentifyStatus::kIllConditioned,
         "the estimate overflowed (non-finite entries); the model was zeroed");
  }
  result.seconds.total = total.lap();
  return result;
}

const char* to_string(IdentifyStatus status) {
  switch (status) {
    case IdentifyStatus::kSuccess:
      return "success";
    case IdentifyStatus::kNotPersistentlyExciting:
      return "not_persistently_exciting";
    case IdentifyStatus::kIllConditioned:
      return "ill_conditioned";
  }
  return "unknown";
}

const char* to_string(OrderRule rule) {
  switch (rule) {
    case OrderRule::kNoiseFloor:
      return "noise_floor";
    case OrderRule::kLargestGap:
      return "largest_gap";
  }
  return "unknown";
}

const char* to_string(BdMethod method) {
  switch (method) {
    case BdMethod::kJointLeastSquares:
      return "ls";
    case BdMethod::kEq11:
      return "eq11";
  }
  return "unknown";
}

const char* to_string(X0Method method) {
  switch (method) {
    case X0Method::kLeastSquares:
      return "ls";
    case X0Method::kEq16:
      return "eq16";
  }
  return "unknown";
}

}  // namespace locoid
