#include "reference/ident/identify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reference/ident/detail/identify_checks.hpp"
#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/detail/message_text.hpp"
#include "reference/ident/detail/order_candidates.hpp"
#include "reference/ident/detail/stopwatch.hpp"
#include "reference/ident/initial_state.hpp"
#include "reference/ident/input_matrices.hpp"
#include "reference/ident/order_selection.hpp"
#include "reference/ident/order_validation.hpp"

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

Eigen::Index largest_block_rows(const SampleSource& source) {
  const Eigen::Index m = source.inputs(), p = source.outputs();
  for (Eigen::Index s = kMaxDefaultBlockRows; s >= 2; --s) {
    Eigen::Index K = 0;
    bool long_enough = true;
    for (std::size_t j = 0; j < source.experiments(); ++j) {
      long_enough = long_enough && source.samples(j) >= 2 * s;
      K += std::max<Eigen::Index>(source.samples(j) - 2 * s + 1, 0);
    }
    if (long_enough && K >= 2 * s * (m + p)) return s;
  }
  return 2;
}

// The data with per-channel means over all samples of all experiments removed, chunk by chunk
// as it is read (one extra pass over the data for the means; each rank sums its own
// experiments, and the sums are added on every rank).
class CenteredSource final : public ForwardingSource {
 public:
  CenteredSource(const SampleSource& data, Eigen::Index chunk_samples, Communicator& comm)
      : ForwardingSource(data) {
    const Eigen::Index m = data.inputs();
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(m + data.outputs(), 1);  // [sum u; sum y]
    double samples = 0;
    for (const std::size_t j : owned_experiments(data, comm.rank(), comm.size()))
      for_each_chunk(data, j, 0, data.samples(j), chunk_samples, [&](const Experiment& e, auto) {
        sums.topRows(m) += e.u.rowwise().sum();
        sums.bottomRows(data.outputs()) += e.y.rowwise().sum();
      });
    all_sum(comm, sums);
    for (std::size_t j = 0; j < data.experiments(); ++j)
      samples += static_cast<double>(data.samples(j));
    means_ = {sums.topRows(m) / samples, sums.bottomRows(data.outputs()) / samples};
  }
  void read(std::size_t j, Eigen::Index first, Eigen::Index count, Experiment& out) const override {
    ForwardingSource::read(j, first, count, out);
    out.u.colwise() -= means_.u_mean;
    out.y.colwise() -= means_.y_mean;
  }
  const OperatingPoint& operating_point() const { return means_; }

 private:
  OperatingPoint means_;
};

// Numerical rank of the input block [U_f; U_p]: its R factor is L's leading 2sm x 2sm corner.
Eigen::Index input_rank(const Eigen::MatrixXd& L, Eigen::Index input_rows) {
  if (input_rows == 0) return 0;  // output-only: no input rows to excite
  const Eigen::VectorXd d = L.diagonal().head(input_rows);
  const double largest = d.maxCoeff();
  return (d.array() > kExcitationTolerance * largest).count();
}

struct InputsAndStates {
  Eigen::MatrixXd B, D;
  std::vector<Eigen::VectorXd> x0;
  double condition_bd = 0, condition_x0 = 0;
  double bd_seconds = 0, x0_seconds = 0;
};

// B, D (stage 4) and every experiment's x0 (stage 5) for the given A and C. With m = 0 there is
// no B or D: only each record's z0 is estimated (eq. 20). B and D end up the same on every rank;
// each rank estimates its own experiments' x0, all of them gathered on rank 0. eq. (11) needs L,
// which only rank 0 has.
InputsAndStates estimate_inputs(const Eigen::MatrixXd& A,
                                const Eigen::MatrixXd& C,
                                const SampleSource& source,
                                const Eigen::MatrixXd& L,
                                Eigen::Index s,
                                const IdentifyOptions& options,
                                Communicator& comm) {
  detail::Stopwatch clock;
  const Eigen::Index n = A.rows(), m = source.inputs(), p = C.rows();
  InputsAndStates out;
  const bool joint = m > 0 && options.bd == BdMethod::kJointLeastSquares;
  if (m == 0) {
    out.B = Eigen::MatrixXd::Zero(n, 0);
    out.D = Eigen::MatrixXd::Zero(p, 0);
  } else {
    InputMatrices bd;
    if (joint) {
      bd = input_matrices_joint(
          A, C, source, options.feedthrough, options.threads, options.chunk_samples, comm);
    } else {
      if (comm.root()) bd = input_matrices_eq11(A, C, L, s, options.feedthrough);
      broadcast(comm, bd.B);
      broadcast(comm, bd.D);
    }
    out.B = std::move(bd.B);
    out.D = std::move(bd.D);
    out.condition_bd = bd.condition_bd;
    if (joint && options.x0 == X0Method::kLeastSquares) {
      out.x0 = std::move(bd.x0);
      out.condition_x0 = bd.condition_x0;
    }
  }
  out.bd_seconds = clock.lap();
  // The joint method already has every x0 unless eq. (16) is asked.
  if (!(joint && options.x0 == X0Method::kLeastSquares)) {
    const StateSpaceModel model{A, out.B, C, out.D};
    const std::vector<std::size_t> owned = owned_experiments(source, comm.rank(), comm.size());
    std::vector<double> conditions(source.experiments(), 0.0);
    out.x0.resize(source.experiments());
    for (const std::size_t j : owned) {
      const InitialState x0 =
          options.x0 == X0Method::kEq16
              ? initial_state_eq16(model, source, j, s)
              : initial_state_least_squares(model, source, j, options.chunk_samples);
      out.x0[j] = x0.x0;
      conditions[j] = x0.condition;
    }
    out.condition_x0 = gather_initial_states(comm, owned, A.rows(), out.x0, conditions);
  }
  out.x0_seconds = clock.lap();
  return out;
}

StateSpaceModel with_inputs(const StateSpaceModel& model, const InputsAndStates& inputs) {
  return {model.A, inputs.B, model.C, inputs.D};
}

// Relative output error over all records: ||y - y_sim||_F / ||y||_F with y_sim simulated from
// each record's estimated x0 (a non-finite simulation counts as +inf), a chunk at a time. Each
// rank simulates its own experiments; the value is the fit on rank 0 only.
double fit_error(const StateSpaceModel& model,
                 const std::vector<Eigen::VectorXd>& x0,
                 const SampleSource& source,
                 Eigen::Index chunk_samples,
                 Communicator& comm) {
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(2, 1);  // [error; energy]
  for (const std::size_t j : owned_experiments(source, comm.rank(), comm.size())) {
    if (!x0[j].allFinite() || !model.B.allFinite() || !model.D.allFinite()) {
      sums(0) = std::numeric_limits<double>::infinity();
      break;
    }
    Eigen::VectorXd x = x0[j];
    for_each_chunk(source, j, 0, source.samples(j), chunk_samples, [&](const Experiment& e, auto) {
      sums(0) += (e.y - simulate_continue(model, e.u, x)).squaredNorm();
      sums(1) += e.y.squaredNorm();
    });
  }
  reduce_sum(comm, sums);
  const double error = sums(0), energy = sums(1);
  if (!std::isfinite(error)) return std::numeric_limits<double>::infinity();
  return energy > 0 ? std::sqrt(error / energy) : std::sqrt(error);
}

bool model_finite(const IdentifyResult& r) {
  bool finite = r.model.A.allFinite() && r.model.B.allFinite() && r.model.C.allFinite() &&
                r.model.D.allFinite();
  for (const Eigen::VectorXd& x0 : r.x0) finite = finite && x0.allFinite();
  return finite;
}

// Runs `stage` on rank 0 only. A NumericalError there (an SVD that did not converge) is raised
// on every rank, so that no rank waits in a collective step that rank 0 never reaches.
template <typename Stage>
void on_root(Communicator& comm, const Stage& stage) {
  std::string failure;
  if (comm.root()) {
    try {
      stage();
    } catch (const detail::NumericalError& e) {
      failure = e.what();
      if (failure.empty()) failure = "numerical failure";
    }
  }
  double failed = failure.empty() ? 0 : 1;
  comm.broadcast({&failed, 1});
  if (failed != 0)
    throw detail::NumericalError(comm.root() ? failure : "numerical failure on rank 0");
}

void flag(IdentifyResult& r, IdentifyStatus status, const std::string& message) {
  if (r.status != IdentifyStatus::kSuccess) {
    r.message += "; " + message;
    return;
  }
  r.status = status;
  r.message = message;
}

// The stability step changed A: the user learns the unconstrained radius, the enforced one and
// what it cost in simulation fit (percentage points, 100 (1 - relative error), on the same data).
std::string stabilized_warning(const StabilityReport& report) {
  const double fit_change = 100.0 * (report.fit_before - report.fit_after);
  char change[32];
  std::snprintf(change, sizeof change, "%+.3g", fit_change);
  const std::string before = report.rho_before >= 1
                                 ? "unstable (rho " + detail::rho_text(report.rho_before) + ")"
                                 : "stable but inside the margin (rho " +
                                       detail::rho_text(report.rho_before) + " > 1 - " +
                                       detail::number_text(report.margin) + ")";
  return "the unconstrained estimate was " + before + "; stabilized to " +
         detail::rho_text(report.rho_after) + " by " + to_string(report.method) + " (fit " +
         change + " points on the estimation data)";
}

}  // namespace

Eigen::Index block_rows_default(std::span<const Experiment> experiments, Eigen::Index order) {
  return block_rows_default(MemorySource(experiments), order);
}

Eigen::Index block_rows_default(const SampleSource& source, Eigen::Index order) {
  const Eigen::Index allowed = largest_block_rows(source);
  if (order > 0)
    return std::min(std::max<Eigen::Index>(2 * order, 2), std::max(allowed, order + 1));
  return allowed;
}

namespace {

std::optional<CenteredSource> centered_if(const SampleSource& data,
                                          const IdentifyOptions& options,
                                          Communicator& comm) {
  if (!options.remove_operating_point) return std::nullopt;
  return std::optional<CenteredSource>(std::in_place, data, options.chunk_samples, comm);
}

// Stages 1-2 on checked data with s block rows: what every order shares (the R factor and the
// SVD of L32). With several ranks every rank runs the same sequence of collective steps; the SVD
// is on rank 0 only.
class SharedStages {
 public:
  SharedStages(const SampleSource& data,
               const IdentifyOptions& options,
               Eigen::Index s,
               Communicator& comm)
      : centered_(centered_if(data, options, comm)), source_(centered_ ? *centered_ : data) {
    detail::Stopwatch clock;
    head_.block_rows = s;
    if (centered_) head_.operating_point = centered_->operating_point();
    const Eigen::Index m = source_.inputs(), p = source_.outputs();

    // Stage 1: [U_f; U_p; Y_p; Y_f] = L Q^T (../shared/DESIGN.md 2.1).
    rf_ = r_factor(source_, s, options.rfactor, options.threads, options.chunk_samples, comm);
    head_.rfactor_used = rf_.used;
    head_.rfactor_note = rf_.note;
    head_.seconds.hankel = rf_.hankel_seconds;
    head_.seconds.rfactor = rf_.factor_seconds;
    clock.lap();
    const Eigen::MatrixXd& L = rf_.L;
    const Eigen::Index yf = 2 * s * m + s * p;
    on_root(comm, [&] {
      const Eigen::Index rank = input_rank(L, 2 * s * m);
      if (rank < 2 * s * m)
        flag(head_,
             IdentifyStatus::kNotPersistentlyExciting,
             "input not persistently exciting of order 2s = " + std::to_string(2 * s) +
                 " (the input Hankel rows have numerical rank " + std::to_string(rank) + " of " +
                 std::to_string(2 * s * m) + "; hint: a richer input or fewer block rows)");

      // Stage 2: SVD of L32, the part of Y_f explained by the past [U_p; Y_p] beyond U_f. After
      // the gram R factor, from the eigen-decomposition of L32 L32^T: L is a Cholesky factor of
      // the data's Gram there, so squaring again loses no accuracy it had (GramLeadingSvd).
      const auto block = L.block(yf, s * m, s * p, s * (m + p));
      if (rf_.used == RFactorStrategy::kGram)
        svd_ = std::make_unique<detail::GramLeadingSvd>(block);
      else
        svd_ = std::make_unique<detail::LeadingSvd>(block);
      head_.singular_values = svd_->sigma();
      head_.seconds.svd = clock.lap();
    });
  }
  SharedStages(const SharedStages&) = delete;
  SharedStages& operator=(const SharedStages&) = delete;

  const SampleSource& source() const { return source_; }
  const Eigen::MatrixXd& L() const { return rf_.L; }
  /// Rank 0 only.
  const detail::SingularSubspace& svd() const { return *svd_; }
  /// The result's fields that stages 1-2 decide.
  const IdentifyResult& head() const { return head_; }

 private:
  std::optional<CenteredSource> centered_;
  const SampleSource& source_;
  RFactor rf_;
  std::unique_ptr<const detail::SingularSubspace> svd_;
  IdentifyResult head_;
};

struct ShiftEstimate {
  Eigen::MatrixXd Gamma, A, C;
  double condition = 0;
};

// Stage 3: Gamma_s = U_n S_n^{1/2}; C = Gamma_s(1:p, :); A from the shift invariance
// Gamma_s(1:(s-1)p, :) A = Gamma_s(p+1:sp, :).
ShiftEstimate shift_estimate(const detail::SingularSubspace& svd,
                             Eigen::Index n,
                             Eigen::Index s,
                             Eigen::Index p) {
  ShiftEstimate out;
  out.Gamma = svd.leading_left_vectors(n) * svd.sigma().head(n).cwiseSqrt().asDiagonal();
  const detail::LeastSquares shift = detail::solve_least_squares(out.Gamma.topRows((s - 1) * p),
                                                                 out.Gamma.bottomRows((s - 1) * p));
  out.A = shift.solution;
  out.C = out.Gamma.topRows(p);
  out.condition = shift.condition;
  return out;
}

// Stages 3-6 for order n (read on rank 0, which broadcasts A and C) after the shared stages 1-2;
// stage 3's result is taken from `known` where given (rank 0).
IdentifyResult complete(const SharedStages& shared,
                        Eigen::Index n_root,
                        const IdentifyOptions& options,
                        Communicator& comm,
                        const ShiftEstimate* known = nullptr) {
  detail::Stopwatch clock;
  IdentifyResult result = shared.head();
  const SampleSource& source = shared.source();
  const Eigen::MatrixXd& L = shared.L();
  const Eigen::Index s = result.block_rows, m = source.inputs(), p = source.outputs();
  Eigen::MatrixXd Gamma;
  on_root(comm, [&] {
    ShiftEstimate shift = known ? *known : shift_estimate(shared.svd(), n_root, s, p);
    Gamma = std::move(shift.Gamma);
    result.model.A = std::move(shift.A);
    result.model.C = std::move(shift.C);
    result.condition.ac = shift.condition;
    result.seconds.ac = clock.lap();
  });
  broadcast(comm, result.model.A);
  broadcast(comm, result.model.C);
  const Eigen::Index n = result.model.A.rows();
  result.order = n;

  // Stages 4-5: B, D and every x0 for the least-squares A.
  InputsAndStates inputs =
      estimate_inputs(result.model.A, result.model.C, source, L, s, options, comm);
  result.seconds.bd = inputs.bd_seconds;
  result.seconds.x0 = inputs.x0_seconds;
  clock.lap();  // stages 4-5 timed themselves; the stability stage starts here
  // Stage 6: stability (docs/stability.md). Whenever A changes, B, D and x0 are estimated again.
  const StabilityMethod method = options.stability == StabilityMethod::kAuto
                                     ? (m > 0 ? StabilityMethod::kLmi : StabilityMethod::kNone)
                                     : options.stability;
  StableA stable;
  on_root(comm, [&] {
    stable = enforce_stability(Gamma, p, result.model.A, method, options.stability_margin);
  });
  result.stability = stable.report;
  double changed = stable.report.changed ? 1 : 0;  // rank 0's verdict, and its A, for every rank
  comm.broadcast({&changed, 1});
  result.stability.changed = changed != 0;
  if (result.stability.changed) broadcast(comm, stable.A);
  result.stability.fit_before =
      fit_error(with_inputs(result.model, inputs), inputs.x0, source, options.chunk_samples, comm);
  if (result.stability.changed) {
    InputsAndStates again = estimate_inputs(stable.A, result.model.C, source, L, s, options, comm);
    StateSpaceModel enforced = result.model;
    enforced.A = stable.A;
    result.stability.fit_after =
        fit_error(with_inputs(enforced, again), again.x0, source, options.chunk_samples, comm);
    result.model.A = stable.A;
    inputs = std::move(again);
  } else {
    result.stability.fit_after = result.stability.fit_before;
  }
  result.stability.fit_increase =
      relative_increase(result.stability.fit_before, result.stability.fit_after);
  result.model.B = inputs.B;
  result.model.D = inputs.D;
  result.x0 = std::move(inputs.x0);
  result.condition.bd = inputs.condition_bd;
  result.condition.x0 = inputs.condition_x0;
  result.seconds.stability = clock.lap();
  if (comm.root() && result.stability.changed && result.stability.success)
    result.warnings.push_back(stabilized_warning(result.stability));
  if (!result.stability.success)
    flag(result,
         IdentifyStatus::kStabilityNotEnforced,
         std::string("stability (") + to_string(method) + "): " + result.stability.message);

  // rho(A) = 1 is an undamped oscillator (exact sinusoids identify to 1 +- 1e-12): only a
  // spectral radius beyond rounding of 1 is called unstable.
  if (m == 0 && method == StabilityMethod::kNone && !(result.stability.rho_after <= 1 + 1e-6))
    flag(result,
         IdentifyStatus::kUnstable,
         "the output-only model is unstable: rho(A) = " +
             detail::rho_text(result.stability.rho_after) +
             " > 1 (hint: --stability lmi, cg or pad enforces rho(A) < 1 for m = 0 too)");

  const double worst = std::max({result.condition.ac, result.condition.bd, result.condition.x0});
  if (!(worst <= kConditionLimit))
    // With m = 0 there is no B/D step (eq. 20): its condition number is not reported.
    flag(result,
         IdentifyStatus::kIllConditioned,
         "a least-squares step is ill conditioned (condition numbers: A/C " +
             detail::number_text(result.condition.ac) +
             (m > 0 ? ", B/D " + detail::number_text(result.condition.bd) : std::string()) +
             ", x0 " + detail::number_text(result.condition.x0) + ")");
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
  return result;
}

// Stages 1-6 on checked data with s block rows.
IdentifyResult identify_checked(const SampleSource& data,
                                const IdentifyOptions& options,
                                Eigen::Index s,
                                Communicator& comm) {
  detail::Stopwatch total;
  const SharedStages shared(data, options, s, comm);
  const Eigen::Index m = data.inputs(), p = data.outputs();
  Eigen::Index n = 0;
  if (comm.root())
    n = options.order > 0
            ? options.order
            : choose_order(shared.svd().sigma(), s * p, s * (m + p), s - 1, options.order_rule);
  IdentifyResult result = complete(shared, n, options, comm);
  result.seconds.total = total.lap();
  return result;
}

// No model to hand out: an empty one (n = 0) of the data's m and p, with the reason.
IdentifyResult numerical_failure(const SampleSource& source, Eigen::Index s, const char* why) {
  const Eigen::Index m = source.inputs(), p = source.outputs();
  IdentifyResult failed;
  failed.block_rows = s;
  failed.model = {Eigen::MatrixXd(0, 0),
                  Eigen::MatrixXd(0, m),
                  Eigen::MatrixXd(p, 0),
                  Eigen::MatrixXd::Zero(p, m)};
  failed.x0.assign(source.experiments(), Eigen::VectorXd(0));
  failed.status = IdentifyStatus::kNumericalFailure;
  failed.message = why;
  return failed;
}

}  // namespace

IdentifyResult identify(std::span<const Experiment> experiments, const IdentifyOptions& options) {
  detail::Stopwatch total;
  detail::check_option_values(options);  // before any work: the validation rule loops over s
  detail::check_experiments(experiments);
  if (options.order == 0 && options.order_rule == OrderRule::kValidation) {
    // The order from held-out fits; then one identification of that order on all the data.
    // Order 0 from the validation: the default rule decides on all the data.
    const OrderValidation validation = validate_orders(experiments, options);
    IdentifyOptions chosen = options;
    chosen.order = validation.order;
    chosen.order_rule = OrderRule::kNoiseFloor;
    if (validation.order > 0) chosen.block_rows = validation.block_rows;  // else the default's s
    IdentifyResult result = identify(experiments, chosen);
    result.validation_fit = validation.fit;
    if (!validation.fallback.empty())
      result.warnings.insert(result.warnings.begin(),
                             "order rule validation: the data are too short to hold a part out (" +
                                 validation.fallback + "); the order is noise-floor's");
    result.seconds.total = total.lap();
    return result;
  }
  return identify(MemorySource(experiments), options);
}

IdentifyResult identify(const SampleSource& source, const IdentifyOptions& options) {
  SerialCommunicator one;
  return identify(source, options, one);
}

IdentifyResult identify(const SampleSource& source,
                        const IdentifyOptions& options,
                        Communicator& comm) {
  detail::check_option_values(options);
  detail::check_source(source);
  if (options.order == 0 && options.order_rule == OrderRule::kValidation) {
    if (comm.size() > 1)
      throw std::invalid_argument(
          "identify: the order rule validation (with order auto) reads the whole data into one "
          "process, got " +
          std::to_string(comm.size()) +
          " ranks (hint: choose the order with one process, then pass --order under mpirun)");
    // The held-out folds are whole experiments: this rule reads the data into memory.
    return identify(read_all(source), options);
  }
  const Eigen::Index s =
      options.block_rows > 0 ? options.block_rows : block_rows_default(source, options.order);
  detail::check_dimensions(source, s, options.order);
  detail::check_options(source, options);
  try {
    return identify_checked(source, options, s, comm);
  } catch (const detail::NumericalError& e) {
    return numerical_failure(source, s, e.what());
  }
}

}  // namespace locoid

namespace locoid::detail {

struct OrderCandidates::State {
  State(std::span<const Experiment> experiments, const IdentifyOptions& options_in)
      : data(experiments), options(options_in) {}
  MemorySource data;
  IdentifyOptions options;
  SerialCommunicator comm;
  std::unique_ptr<const SharedStages> shared;  // null when stages 1-2 failed numerically
  std::string failure;                         // their NumericalError
  Eigen::VectorXd no_values;
  std::vector<std::optional<ShiftEstimate>> shifts;  // stage 3 of order n, once asked for
  // Stage 3 of order n, computed once (NumericalError where it fails).
  const ShiftEstimate& shift(Eigen::Index n) {
    std::optional<ShiftEstimate>& known = shifts[static_cast<std::size_t>(n)];
    if (!known) known = shift_estimate(shared->svd(), n, options.block_rows, data.outputs());
    return *known;
  }
};

OrderCandidates::OrderCandidates(std::span<const Experiment> experiments,
                                 const IdentifyOptions& options,
                                 Eigen::Index s)
    : state_(std::make_unique<State>(experiments, options)) {
  State& st = *state_;
  st.options.block_rows = s;
  st.options.order = 0;
  st.options.order_rule = OrderRule::kNoiseFloor;  // not used: every order is given
  st.shifts.resize(static_cast<std::size_t>(s));
  check_option_values(st.options);
  check_experiments(experiments);
  check_source(st.data);
  check_dimensions(st.data, s, 0);
  check_options(st.data, st.options);
  try {
    st.shared = std::make_unique<const SharedStages>(st.data, st.options, s, st.comm);
  } catch (const NumericalError& e) {
    st.failure = e.what();
  }
}

OrderCandidates::~OrderCandidates() = default;

const Eigen::VectorXd& OrderCandidates::singular_values() const {
  return state_->shared ? state_->shared->svd().sigma() : state_->no_values;
}

double OrderCandidates::unconstrained_radius(Eigen::Index n) {
  State& st = *state_;
  const Eigen::Index s = st.options.block_rows;
  if (n < 1 || n >= s)
    throw std::logic_error("unconstrained_radius: n out of range (bug in locoid)");
  if (!st.shared) return std::numeric_limits<double>::infinity();
  try {
    return spectral_radius(st.shift(n).A);
  } catch (const NumericalError&) {
    return std::numeric_limits<double>::infinity();
  }
}

IdentifyResult OrderCandidates::identify(Eigen::Index n, StabilityMethod stability) {
  State& st = *state_;
  const Eigen::Index s = st.options.block_rows;
  if (n < 1 || n >= s)
    throw std::logic_error("OrderCandidates::identify: n out of range (bug in locoid)");
  if (!st.shared) return numerical_failure(st.data, s, st.failure.c_str());
  IdentifyOptions options = st.options;
  options.order = n;
  options.stability = stability;
  detail::Stopwatch clock;
  try {
    SerialCommunicator one;
    IdentifyResult result = complete(*st.shared, n, options, one, &st.shift(n));
    const StageTimes& shared = st.shared->head().seconds;
    result.seconds.total = shared.hankel + shared.rfactor + shared.svd + clock.lap();
    return result;
  } catch (const NumericalError& e) {
    return numerical_failure(st.data, s, e.what());
  }
}

}  // namespace locoid::detail
