/// @file
/// The stages after the R factor, on the SLICOT case (n = 10, m = 3, p = 24, K = 10 experiments of
/// N = 1000, s = 20, 30 dB): the SVD of L32, the joint B/D/x0 least squares, and the stability
/// step (each method on an A made unstable on purpose, plus the no-op path of a stable A).

#include <Eigen/Eigenvalues>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "reference/ident/detail/lapack.hpp"
#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/input_matrices.hpp"
#include "reference/ident/r_factor.hpp"
#include "reference/ident/stability.hpp"

namespace locoid::bench {
namespace {

constexpr Eigen::Index kN = 10, kM = 3, kP = 24, kS = 20;

/// Everything the later stages start from, computed once.
struct StageInputs {
  std::vector<Experiment> experiments;
  Eigen::MatrixXd L32, Gamma, A, C;
};

const StageInputs& stage_inputs() {
  static const StageInputs inputs = [] {
    StageInputs in;
    in.experiments = system_data(kN, kM, kP, 10, 1000, 30, 1).experiments;
    const RFactor rf = r_factor(in.experiments, kS, RFactorStrategy::kDenseQr);
    const Eigen::Index yf = 2 * kS * kM + kS * kP;
    in.L32 = rf.L.block(yf, kS * kM, kS * kP, kS * (kM + kP));
    const detail::LeftSvd svd = detail::left_svd(in.L32);
    in.Gamma = svd.U.leftCols(kN) * svd.sigma.head(kN).cwiseSqrt().asDiagonal();
    in.A = detail::solve_least_squares(in.Gamma.topRows((kS - 1) * kP),
                                       in.Gamma.bottomRows((kS - 1) * kP))
               .solution;
    in.C = in.Gamma.topRows(kP);
    return in;
  }();
  return inputs;
}

/// identify()'s SVD (every singular value, the n leading left vectors) or, for comparison, the
/// one-shot dgesdd of all of U and V.
void BM_svd(benchmark::State& state, bool leading_only) {
  const StageInputs& in = stage_inputs();
  for (auto _ : state) {
    if (leading_only) {
      const detail::LeadingSvd svd(in.L32);
      const Eigen::MatrixXd U = svd.leading_left_vectors(kN);
      benchmark::DoNotOptimize(U.data());
    } else {
      const detail::LeftSvd svd = detail::left_svd(in.L32);
      benchmark::DoNotOptimize(svd.U.data());
    }
  }
  state.counters["rows"] = static_cast<double>(in.L32.rows());
  state.counters["cols"] = static_cast<double>(in.L32.cols());
  const auto rows = static_cast<double>(in.L32.rows()), cols = static_cast<double>(in.L32.cols());
  finish(state, leading_only ? leading_svd_flops(rows, cols, kN) : svd_flops(rows, cols));
}

void BM_bd_x0(benchmark::State& state) {
  const StageInputs& in = stage_inputs();
  for (auto _ : state) {
    const InputMatrices bd = input_matrices_joint(in.A, in.C, in.experiments, true);
    benchmark::DoNotOptimize(bd.B.data());
  }
  double samples = 0;
  for (const Experiment& e : in.experiments) samples += static_cast<double>(e.samples());
  finish(state, bd_flops(samples, kN, kM, kP));
}

/// method: the StabilityMethod; `unstable` scales A to rho = 1.05 so that the method must act.
void BM_stability(benchmark::State& state, StabilityMethod method, bool unstable) {
  const StageInputs& in = stage_inputs();
  Eigen::MatrixXd A = in.A;
  if (unstable) A *= 1.05 / spectral_radius(A);
  StabilityReport report;
  for (auto _ : state) {
    const StableA stable = enforce_stability(in.Gamma, kP, A, method, 1e-3);
    report = stable.report;
    benchmark::DoNotOptimize(stable.A.data());
  }
  state.counters["rho_before"] = report.rho_before;
  state.counters["rho_after"] = report.rho_after;
  state.counters["solver_iterations"] = report.iterations;
  state.counters["success"] = report.success ? 1 : 0;
  finish(state, 0);
}

}  // namespace

void register_stage_benchmarks(bool /*full*/) {
  for (const bool leading : {true, false})
    benchmark::RegisterBenchmark(
        leading ? "BM_svd/n:10/m:3/p:24/s:20/leading" : "BM_svd/n:10/m:3/p:24/s:20/dgesdd_full",
        BM_svd,
        leading)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark("BM_bd_x0/n:10/m:3/p:24/K:10/N:1000", BM_bd_x0)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (const StabilityMethod method :
       {StabilityMethod::kLmi, StabilityMethod::kConstraintGeneration, StabilityMethod::kPad})
    benchmark::RegisterBenchmark(
        (std::string("BM_stability/") + to_string(method) + "/unstable").c_str(),
        BM_stability,
        method,
        true)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark(
      "BM_stability/lmi/stable", BM_stability, StabilityMethod::kLmi, false)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace locoid::bench
