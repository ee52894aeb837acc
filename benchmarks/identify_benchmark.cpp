/// @file
/// locoid::identify end to end: the SLICOT case (n = 10, m = 3, p = 24, K = 10 experiments of
/// N = 1000, s = 20) on exact and 30 dB data for each R-factor strategy, a sweep in N, and the
/// paper's seven-model workload (workload.hpp). Counters: the mean seconds of each stage as
/// identify() measures them (StageTimes), so the suite's report can show the breakdown.

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "benchmarks/workload.hpp"
#include "reference/ident/identify.hpp"

namespace locoid::bench {

const std::vector<WorkloadModel>& paper_workload() {
  static const std::vector<WorkloadModel> models = [] {
    std::vector<WorkloadModel> out{{"preprocessing", 10, 0, 3, {}},
                                   {"ps", 10, 3, 3, {}},
                                   {"s1_right_leg", 15, 3, 12, {}},
                                   {"s2_left_leg", 15, 3, 12, {}},
                                   {"s3_spine", 10, 3, 18, {}},
                                   {"s4_right_arm", 10, 3, 12, {}},
                                   {"s5_left_arm", 10, 3, 12, {}}};
    std::uint64_t seed = 100;
    for (WorkloadModel& model : out)
      model.experiments = system_data(model.n, model.m, model.p, 10, 1000, 30, seed++).experiments;
    return out;
  }();
  return models;
}

namespace {

// The performance gate's deliberately slowed stage (benchmarks/gate.py --force-rfactor):
// LOCOID_BENCH_FORCE_RFACTOR=qr|stream|gram replaces the benchmark's strategy, so the gate can be
// shown to fail without a code edit. Unset (every normal run): the registered strategy.
RFactorStrategy forced_rfactor(RFactorStrategy registered) {
  const char* forced = std::getenv("LOCOID_BENCH_FORCE_RFACTOR");
  if (forced == nullptr) return registered;
  if (const std::optional<RFactorStrategy> s = find_enum<RFactorStrategy>(forced)) return *s;
  throw std::invalid_argument(std::string("LOCOID_BENCH_FORCE_RFACTOR: expected ") +
                              enum_choices<RFactorStrategy>() + ", got '" + forced + "'");
}

void add_stage_counters(benchmark::State& state, const StageTimes& sum) {
  const double n = static_cast<double>(state.iterations());
  state.counters["hankel_s"] = sum.hankel / n;
  state.counters["rfactor_s"] = sum.rfactor / n;
  state.counters["svd_s"] = sum.svd / n;
  state.counters["ac_s"] = sum.ac / n;
  state.counters["bd_s"] = sum.bd / n;
  state.counters["x0_s"] = sum.x0 / n;
  state.counters["stability_s"] = sum.stability / n;
  state.counters["total_s"] = sum.total / n;
}

void accumulate(StageTimes& sum, const StageTimes& t) {
  sum.hankel += t.hankel;
  sum.rfactor += t.rfactor;
  sum.svd += t.svd;
  sum.ac += t.ac;
  sum.bd += t.bd;
  sum.x0 += t.x0;
  sum.stability += t.stability;
  sum.total += t.total;
}

/// identify() on K = 10 experiments of N samples of the (10, 3, 24) system, order 10.
void BM_identify(benchmark::State& state,
                 Eigen::Index N,
                 Eigen::Index s,
                 double snr_db,
                 RFactorStrategy strategy,
                 int threads) {
  const std::vector<Experiment> data = system_data(10, 3, 24, 10, N, snr_db, 1).experiments;
  IdentifyOptions options;
  options.order = 10;
  options.block_rows = s;
  options.rfactor = forced_rfactor(strategy);
  options.threads = threads;
  StageTimes sum;
  IdentifyResult result;
  const double rss = reset_peak_rss();
  for (auto _ : state) {
    result = identify(data, options);
    benchmark::DoNotOptimize(result.model.A.data());
    accumulate(sum, result.seconds);
  }
  add_peak_memory(state, rss);
  add_stage_counters(state, sum);
  state.counters["threads"] = threads;  // IdentifyOptions::threads (BLAS threads: blas_threads)
  state.counters["used_gram"] = result.rfactor_used == RFactorStrategy::kGram ? 1 : 0;
  state.counters["status_ok"] = result.status == IdentifyStatus::kSuccess ? 1 : 0;
  if (result.rfactor_used != strategy)
    state.SetLabel(std::string("rfactor used: ") + to_string(result.rfactor_used) +
                   (options.rfactor != strategy ? " (forced by LOCOID_BENCH_FORCE_RFACTOR)" : ""));
  state.SetItemsProcessed(state.iterations() * N * 10);  // samples per second
  finish(state, 0);
}

/// All seven models of the paper's workload, one identify() each (s = 2n, default options but
/// the R-factor strategy).
void BM_workload(benchmark::State& state, RFactorStrategy strategy, int threads) {
  const std::vector<WorkloadModel>& models = paper_workload();
  StageTimes sum;
  int failures = 0;
  const double rss = reset_peak_rss();
  for (auto _ : state) {
    for (const WorkloadModel& model : models) {
      IdentifyOptions options;
      options.order = model.n;
      options.block_rows = 2 * model.n;
      options.rfactor = strategy;
      options.threads = threads;
      const IdentifyResult result = identify(model.experiments, options);
      benchmark::DoNotOptimize(result.model.A.data());
      accumulate(sum, result.seconds);
      failures += result.status == IdentifyStatus::kSuccess ? 0 : 1;
    }
  }
  add_peak_memory(state, rss);
  add_stage_counters(state, sum);
  state.counters["models"] = static_cast<double>(models.size());
  state.counters["non_success"] = failures;
  state.counters["threads"] = threads;
  finish(state, 0);
}

std::string snr_name(double snr_db) {
  return snr_db == std::numeric_limits<double>::infinity()
             ? "exact"
             : std::to_string(static_cast<int>(snr_db)) + "dB";
}

}  // namespace

void register_identify_benchmarks(bool /*full*/) {
  const double exact = std::numeric_limits<double>::infinity();
  for (const double snr : {exact, 30.0})
    for (const RFactorStrategy strategy : {RFactorStrategy::kDenseQr,
                                           RFactorStrategy::kStream,
                                           RFactorStrategy::kGram,
                                           RFactorStrategy::kAuto})
      for (const int threads : {1, 2}) {
        const std::string name = "BM_identify/slicot_case/" + snr_name(snr) +
                                 "/rfactor:" + to_string(strategy) +
                                 "/threads:" + std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), BM_identify, 1000, 20, snr, strategy, threads)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
  // Sweep in N (per experiment) at s = 20, 20 dB, default strategy.
  for (const Eigen::Index N : {250, 4000})
    benchmark::RegisterBenchmark(
        ("BM_identify/sweep/N:" + std::to_string(N) + "/s:20/20dB").c_str(),
        BM_identify,
        N,
        20,
        20.0,
        RFactorStrategy::kDenseQr,
        1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  for (const RFactorStrategy strategy : {RFactorStrategy::kDenseQr, RFactorStrategy::kAuto})
    for (const int threads : {1, 2})
      benchmark::RegisterBenchmark((std::string("BM_workload/seven_models/30dB/rfactor:") +
                                    to_string(strategy) + "/threads:" + std::to_string(threads))
                                       .c_str(),
                                   BM_workload,
                                   strategy,
                                   threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
}

}  // namespace locoid::bench
