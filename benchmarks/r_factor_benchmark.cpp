/// @file
/// The R factor of each strategy (qr, stream with 1 and 2 threads, gram, auto) over N and s for
/// (m, p) = (3, 24) and (3, 12); LAPACK's own DGEQRF on the same K x r shape; the DGEMM
/// reference; and (LOCOID_BENCH_FULL=1) the peak memory of stream on 1e7 samples.
/// One record of N i.i.d. uniform samples each (no system behind the data: timing only).

#include <lapacke.h>

#include <string>

#include "benchmarks/bench_util.hpp"
#include "benchmarks/benchmarks.hpp"
#include "reference/ident/hankel.hpp"
#include "reference/ident/r_factor.hpp"

extern "C" void dgemm_(const char*,
                       const char*,
                       const int*,
                       const int*,
                       const int*,
                       const double*,
                       const double*,
                       const int*,
                       const double*,
                       const int*,
                       const double*,
                       double*,
                       const int*,
                       std::size_t,
                       std::size_t);

namespace locoid::bench {
namespace {

constexpr Eigen::Index kInputs = 3;
// Default (CI) sweep: dense-cost strategies only up to this many flops per call (~2-4 s at one
// thread); the full sweep lifts it to kFullMaxFlops and bounds dense qr's K x r copy instead.
constexpr double kDefaultMaxFlops = 1.0e11;
constexpr double kFullMaxFlops = 2.5e12;
constexpr double kFullMaxDenseBytes = 2.0 * 1024 * 1024 * 1024;

struct Shape {
  Eigen::Index N, s, p;
  Eigen::Index r() const { return 2 * s * (kInputs + p); }
  Eigen::Index K() const { return hankel_columns(N, s); }
  std::string name() const {
    return "N:" + std::to_string(N) + "/s:" + std::to_string(s) + "/p:" + std::to_string(p);
  }
};

double strategy_flops(RFactorStrategy used, const Shape& shape, int threads) {
  const double K = static_cast<double>(shape.K()), r = static_cast<double>(shape.r());
  switch (used) {
    case RFactorStrategy::kGram:
      return gram_flops(K, static_cast<double>(kInputs + shape.p), r);
    case RFactorStrategy::kStream:
      // dtpqrt folds: 2 K r^2; merging the threads' factors: 2 r^3 / 3 each.
      return 2 * K * r * r + (threads - 1) * 2 * r * r * r / 3;
    default:
      return qr_flops(K, r);
  }
}

void BM_r_factor(benchmark::State& state, Shape shape, RFactorStrategy strategy, int threads) {
  const std::vector<Experiment> data{random_experiment(kInputs, shape.p, shape.N, 7)};
  const double rss = reset_peak_rss();
  RFactorStrategy used = strategy;
  std::string note;
  for (auto _ : state) {
    const RFactor rf = r_factor(data, shape.s, strategy, threads);
    used = rf.used;
    note = rf.note;
    benchmark::DoNotOptimize(rf.L.data());
  }
  if (!note.empty()) state.SetLabel(note);
  add_peak_memory(state, rss);
  const double bytes = 8.0 * static_cast<double>(shape.N * (kInputs + shape.p));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["input_MiB"] = bytes / (1024.0 * 1024.0);
  state.counters["rfactor_threads"] = threads;
  state.counters["r"] = static_cast<double>(shape.r());
  state.counters["K"] = static_cast<double>(shape.K());
  state.counters["used_gram"] = used == RFactorStrategy::kGram ? 1 : 0;
  finish(state, strategy_flops(used, shape, threads));
}

/// LAPACK's DGEQRF alone on a K x r matrix (the target: dense qr >= 80% of this rate). The
/// matrix is restored outside the timed region.
void BM_dgeqrf(benchmark::State& state, Shape shape) {
  const Experiment e = random_experiment(0, shape.r(), shape.K(), 11);
  const Eigen::MatrixXd pristine = e.y.transpose();  // K x r
  Eigen::MatrixXd A = pristine;
  Eigen::VectorXd tau(shape.r());
  const double rss = reset_peak_rss();
  for (auto _ : state) {
    const lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR,
                                           static_cast<lapack_int>(A.rows()),
                                           static_cast<lapack_int>(A.cols()),
                                           A.data(),
                                           static_cast<lapack_int>(A.rows()),
                                           tau.data());
    if (info != 0) state.SkipWithError("dgeqrf failed");
    benchmark::DoNotOptimize(A.data());
    state.PauseTiming();
    A = pristine;
    state.ResumeTiming();
  }
  add_peak_memory(state, rss);
  state.counters["r"] = static_cast<double>(shape.r());
  state.counters["K"] = static_cast<double>(shape.K());
  finish(state, qr_flops(static_cast<double>(shape.K()), static_cast<double>(shape.r())));
}

/// The machine's DGEMM rate in this run (n x n times n x n), the reference of frac_dgemm.
void BM_dgemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXd a = random_experiment(0, n, n, 3).y, b = random_experiment(0, n, n, 5).y;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  const double one = 1, zero = 0;
  for (auto _ : state) {
    dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n, 1, 1);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["dgemm_gflops_startup"] = dgemm_gflops();
  finish(state, gemm_flops(n));
}

/// stream on 1e7 samples, (m, p) = (3, 24), s = 20: peak resident memory *in excess of the
/// input data* (VmHWM reset after the 2.2 GB input is built), next to what dense qr's K x r copy
/// would take (never run).
void BM_r_factor_stream_memory(benchmark::State& state, Eigen::Index N, int threads) {
  const Shape shape{N, 20, 24};
  const std::vector<Experiment> data{random_experiment(kInputs, shape.p, shape.N, 13)};
  const double rss = reset_peak_rss();
  for (auto _ : state) {
    const RFactor rf = r_factor(data, shape.s, RFactorStrategy::kStream, threads);
    benchmark::DoNotOptimize(rf.L.data());
  }
  add_peak_memory(state, rss);
  const double mib = 1024.0 * 1024.0;
  state.counters["rss_after_input_MiB"] = rss / mib;
  state.counters["input_MiB"] = 8.0 * static_cast<double>(shape.N * (kInputs + shape.p)) / mib;
  state.counters["qr_would_need_GiB"] =
      8.0 * static_cast<double>(shape.K()) * static_cast<double>(shape.r()) / (mib * 1024.0);
  state.counters["rfactor_threads"] = threads;
  finish(state, strategy_flops(RFactorStrategy::kStream, shape, threads));
}

}  // namespace

void register_r_factor_benchmarks(bool full) {
  benchmark::RegisterBenchmark("BM_dgemm", BM_dgemm)
      ->Arg(2000)
      ->ArgName("n")
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  std::vector<Eigen::Index> sizes{1'000, 10'000, 100'000};
  if (full) sizes.push_back(1'000'000);
  for (const Eigen::Index p : {24, 12})
    for (const Eigen::Index N : sizes)
      for (const Eigen::Index s : {5, 10, 20, 40}) {
        const Shape shape{N, s, p};
        if (shape.K() < shape.r()) continue;  // L would not be square: too few windows
        const double dense =
            qr_flops(static_cast<double>(shape.K()), static_cast<double>(shape.r()));
        const double dense_bytes = 8.0 * static_cast<double>(shape.K() * shape.r());
        const bool dense_ok = full ? dense <= kFullMaxFlops && dense_bytes <= kFullMaxDenseBytes
                                   : dense <= kDefaultMaxFlops;
        const bool stream_ok = dense <= (full ? kFullMaxFlops : kDefaultMaxFlops);
        const auto add = [&](RFactorStrategy strategy, int threads) {
          const std::string name = std::string("BM_r_factor/") + to_string(strategy) + "/" +
                                   shape.name() + "/threads:" + std::to_string(threads);
          benchmark::RegisterBenchmark(name.c_str(), BM_r_factor, shape, strategy, threads)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime();
        };
        if (dense_ok) {
          add(RFactorStrategy::kDenseQr, 1);
          benchmark::RegisterBenchmark(("BM_dgeqrf/" + shape.name()).c_str(), BM_dgeqrf, shape)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime();
        }
        if (stream_ok) {
          add(RFactorStrategy::kStream, 1);
          add(RFactorStrategy::kStream, 2);
        }
        add(RFactorStrategy::kGram, 1);
        add(RFactorStrategy::kAuto, 1);
      }
  // Stream's working set is O(r^2 + r chunk) per thread, independent of N: N = 1e6 checks that
  // quickly (2.3e12 flops), 1e7 (2.3e13 flops, tens of minutes on 2 cores) is the target case.
  if (full)
    for (const Eigen::Index N : {1'000'000, 10'000'000})
      for (const int threads : {1, 2})
        benchmark::RegisterBenchmark(("BM_r_factor_stream_memory/N:" + std::to_string(N) +
                                      "/s:20/p:24/threads:" + std::to_string(threads))
                                         .c_str(),
                                     BM_r_factor_stream_memory,
                                     N,
                                     threads)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
}

}  // namespace locoid::bench
