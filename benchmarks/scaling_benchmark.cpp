/// @file
/// The N sweep (docs/scale.md, "Linear time"): default identify() on N = 1e4 ... 1e7 samples (10
/// experiments of N / 10) of the SLICOT case's shape (n = 10, m = 3, p = 24, s = 20, 30 dB),
/// read from a StreamedSource, which makes each chunk when it is read, so that the data are never
/// in memory and the peak memory is identify()'s own. Counters: threads, chunk length, peak
/// memory, bytes read, the seconds spent making the samples (source_s, what reading a file would
/// cost instead) and samples per second. 1e6 and 1e7 only with LOCOID_BENCH_FULL=1 (about 6
/// and 55 s an iteration on one core), 1e8 only with LOCOID_BENCH_1E8=1 as well (about 9 min:
/// 1e8 x 27 float64 = 21.6 GB of samples, made chunk by chunk in each of identify()'s three
/// passes over the data, 65 GB read in all; a file of it would take 21.6 GB of a CI disk).

#include <cstdint>
#include <string>
#include <vector>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "benchmarks/streamed_source.hpp"
#include "reference/ident/identify.hpp"

namespace locoid::bench {
namespace {

constexpr std::size_t kExperiments = 10;

void BM_identify_scaling(benchmark::State& state, Eigen::Index samples) {
  const StreamedSource source(10, 3, 24, kExperiments, samples / kExperiments, 30, 1);
  IdentifyOptions options;  // the defaults but the order and s of the SLICOT case
  options.order = 10;
  options.block_rows = 20;
  IdentifyResult result;
  const double rss = reset_peak_rss();
  const std::uint64_t bytes_before = source.bytes_read();
  const double read_before = source.read_seconds();
  for (auto _ : state) {
    result = identify(source, options);
    benchmark::DoNotOptimize(result.model.A.data());
  }
  add_peak_memory(state, rss);
  const double iterations = static_cast<double>(state.iterations());
  state.counters["peak_rss_MiB"] = peak_rss() / (1024.0 * 1024.0);
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["threads"] = options.threads;  // IdentifyOptions::threads (BLAS: blas_threads)
  state.counters["chunk_samples"] = static_cast<double>(options.chunk_samples);
  state.counters["bytes_read"] =
      static_cast<double>(source.bytes_read() - bytes_before) / iterations;
  state.counters["source_s"] = (source.read_seconds() - read_before) / iterations;
  state.counters["used_gram"] = result.rfactor_used == RFactorStrategy::kGram ? 1 : 0;
  state.counters["status_ok"] = result.status == IdentifyStatus::kSuccess ? 1 : 0;
  // The first 50 Markov parameters against the truth's, relative: the identification worked.
  const Eigen::MatrixXd truth_markov = markov_parameters(source.truth(), 50);
  state.counters["markov_rel_error"] =
      (markov_parameters(result.model, 50) - truth_markov).norm() / truth_markov.norm();
  state.SetItemsProcessed(state.iterations() * samples);  // samples per second
  finish(state, 0);
}

}  // namespace

void register_scaling_benchmarks(bool full) {
  std::vector<Eigen::Index> sizes = {10'000, 100'000};
  if (full) sizes.insert(sizes.end(), {1'000'000, 10'000'000});
  if (full && env_flag("LOCOID_BENCH_1E8")) sizes.push_back(100'000'000);
  for (const Eigen::Index N : sizes)
    benchmark::RegisterBenchmark(
        ("BM_identify_scaling/streamed/N:" + std::to_string(N) + "/s:20/30dB").c_str(),
        BM_identify_scaling,
        N)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
}

}  // namespace locoid::bench
