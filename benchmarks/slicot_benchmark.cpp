/// @file
/// SLICOT (IB01AD + IB01BD JOB = A + IB01CD per experiment, slicot_ib01.hpp) on the same data as
/// identify_benchmark.cpp, in the same run, so that locoid is compared by ratio: the SLICOT case
/// on exact and 30 dB data with ALG = Q and ALG = C, and the seven-model workload. ALG = C fails
/// on exact multi-experiment data (../shared/notes/SLICOT.md 2): that benchmark reports the error.

#include <limits>
#include <string>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "benchmarks/workload.hpp"
#include "peers/slicot/slicot_ib01.hpp"

namespace locoid::bench {
namespace {

using slicot::slicot_ib01;
using slicot::SlicotAlgorithm;
using slicot::SlicotMethod;
using slicot::SlicotResult;

void add_slicot_counters(benchmark::State& state, double rfactor, double system, double x0) {
  const double n = static_cast<double>(state.iterations());
  state.counters["ib01ad_s"] = rfactor / n;
  state.counters["ib01bd_s"] = system / n;
  state.counters["ib01cd_s"] = x0 / n;
}

void BM_slicot(benchmark::State& state, double snr_db, SlicotAlgorithm algorithm) {
  const std::vector<Experiment> data = system_data(10, 3, 24, 10, 1000, snr_db, 1).experiments;
  double rfactor = 0, system = 0, x0 = 0;
  const double rss = reset_peak_rss();
  for (auto _ : state) {
    const SlicotResult result = slicot_ib01(data, 10, 20, algorithm, SlicotMethod::kMoesp);
    rfactor += result.rfactor_seconds;
    system += result.system_seconds;
    x0 += result.x0_seconds;
    if (!result.ok()) {
      state.SkipWithError(("SLICOT failed: " + result.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(result.model.A.data());
  }
  add_peak_memory(state, rss);
  add_slicot_counters(state, rfactor, system, x0);
  finish(state, 0);
}

void BM_slicot_workload(benchmark::State& state, SlicotAlgorithm algorithm) {
  const std::vector<WorkloadModel>& models = paper_workload();
  double rfactor = 0, system = 0, x0 = 0;
  int failures = 0;
  for (auto _ : state) {
    for (const WorkloadModel& model : models) {
      const SlicotResult result =
          slicot_ib01(model.experiments, model.n, 2 * model.n, algorithm, SlicotMethod::kMoesp);
      rfactor += result.rfactor_seconds;
      system += result.system_seconds;
      x0 += result.x0_seconds;
      failures += result.ok() ? 0 : 1;
      benchmark::DoNotOptimize(result.model.A.data());
    }
  }
  add_slicot_counters(state, rfactor, system, x0);
  state.counters["failures"] = failures;
  finish(state, 0);
}

}  // namespace

void register_slicot_benchmarks(bool /*full*/) {
  const double exact = std::numeric_limits<double>::infinity();
  for (const SlicotAlgorithm algorithm : {SlicotAlgorithm::kQr, SlicotAlgorithm::kCholesky}) {
    for (const double snr : {exact, 30.0}) {
      const std::string name = std::string("BM_slicot/slicot_case/") +
                               (snr == exact ? "exact" : "30dB") + "/alg:" + to_string(algorithm);
      benchmark::RegisterBenchmark(name.c_str(), BM_slicot, snr, algorithm)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
    benchmark::RegisterBenchmark(
        (std::string("BM_slicot_workload/seven_models/30dB/alg:") + to_string(algorithm)).c_str(),
        BM_slicot_workload,
        algorithm)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace locoid::bench
