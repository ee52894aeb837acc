/// @file
/// End-to-end and per-stage cost of locoid::identify on the paper-sized problem
/// (n = 10, m = 3, p = 24, K = 10 experiments of N = 1000 samples, s = 20), plus a sweep in N.
/// The stage times are identify()'s own StageTimes, averaged over the iterations and reported
/// as counters (seconds). OPENBLAS_NUM_THREADS and OpenBLAS's thread count go into the context.
/// Timings are never asserted anywhere; see benchmarks/README.md for how to record them.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "reference/ident/identify.hpp"
#include "reference/ident/r_factor.hpp"
#include "synthetic/random_system.hpp"

extern "C" int openblas_get_num_threads(void);  // OpenBLAS's own API (no header in Debian's -dev)

namespace {

struct Problem {
  std::vector<locoid::Experiment> experiments;
  locoid::IdentifyOptions options;
};

/// The benchmark problem: a fixed-seed system and K noisy (20 dB) experiments of N samples.
Problem make_problem(Eigen::Index samples, Eigen::Index block_rows) {
  std::mt19937_64 rng(1);
  locoid::synthetic::SystemSpec system;
  system.n = 10;
  system.m = 3;
  system.p = 24;
  const locoid::StateSpaceModel truth = locoid::synthetic::random_system(rng, system);
  locoid::synthetic::ExperimentSpec spec;
  spec.experiments = 10;
  spec.samples_min = samples;
  spec.samples_max = samples;
  spec.snr_db = 20;
  Problem problem;
  problem.experiments = locoid::synthetic::simulate_experiments(truth, rng, spec).experiments;
  problem.options.order = system.n;
  problem.options.block_rows = block_rows;
  return problem;
}

/// identify() end to end; counters are the mean seconds of each stage.
void BM_identify(benchmark::State& state) {
  const Problem problem = make_problem(state.range(0), state.range(1));
  locoid::StageTimes sum;
  for (auto _ : state) {
    const locoid::IdentifyResult result = locoid::identify(problem.experiments, problem.options);
    benchmark::DoNotOptimize(result.model.A.data());
    const locoid::StageTimes& t = result.seconds;
    sum.hankel += t.hankel;
    sum.rfactor += t.rfactor;
    sum.svd += t.svd;
    sum.ac += t.ac;
    sum.bd += t.bd;
    sum.x0 += t.x0;
    sum.stability += t.stability;
    sum.total += t.total;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["hankel_s"] = sum.hankel / n;
  state.counters["rfactor_s"] = sum.rfactor / n;
  state.counters["svd_s"] = sum.svd / n;
  state.counters["ac_s"] = sum.ac / n;
  state.counters["bd_s"] = sum.bd / n;
  state.counters["x0_s"] = sum.x0 / n;
  state.counters["stability_s"] = sum.stability / n;
  state.counters["total_s"] = sum.total / n;
  state.counters["openblas_threads"] = openblas_get_num_threads();
  state.SetItemsProcessed(state.iterations() * state.range(0) * 10);  // samples per second
}

/// The R factor alone (Hankel data + QR), the dominant stage by the cost model (DESIGN.md 7).
void BM_r_factor(benchmark::State& state) {
  const Problem problem = make_problem(state.range(0), state.range(1));
  for (auto _ : state) {
    const locoid::RFactor r =
        locoid::r_factor(problem.experiments, state.range(1), locoid::RFactorStrategy::kDenseQr);
    benchmark::DoNotOptimize(r.L.data());
  }
  // Dense QR of a K x r matrix: about 2 K r^2 flops (DESIGN.md section 7).
  const double r = 2.0 * static_cast<double>(state.range(1)) * (3 + 24);
  const double k = 10.0 * static_cast<double>(state.range(0) - 2 * state.range(1) + 1);
  state.counters["qr_flops"] = benchmark::Counter(
      2 * k * r * r * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["openblas_threads"] = openblas_get_num_threads();
}

// {N, s}: the paper-sized case first, then a sweep in N at s = 20.
BENCHMARK(BM_identify)
    ->ArgNames({"N", "s"})
    ->Args({1000, 20})
    ->Args({250, 20})
    ->Args({4000, 20})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_r_factor)
    ->ArgNames({"N", "s"})
    ->Args({1000, 20})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  const char* threads = std::getenv("OPENBLAS_NUM_THREADS");
  benchmark::AddCustomContext("OPENBLAS_NUM_THREADS", threads ? threads : "unset");
  benchmark::AddCustomContext("openblas_get_num_threads",
                              std::to_string(openblas_get_num_threads()));
  benchmark::AddCustomContext("problem", "n=10 m=3 p=24 K=10 SNR=20dB order=10");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
