/// @file
/// Shared pieces of the benchmark suite: data, flop formulas, memory and thread counters, the
/// DGEMM reference rate. Flop formulas are documented in benchmarks/README.md; every one is a
/// nominal operation count of the algorithm, not a hardware counter.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::bench {

/// Whether environment variable `name` is set to "1".
bool env_flag(const char* name);
/// True when LOCOID_BENCH_FULL=1: registers the big sizes (N = 1e6, 1e7).
bool full_suite();

/// One record of N samples of i.i.d. uniform [-1, 1) data (m inputs, p outputs) from a fixed
/// seed: fast enough for 1e7 samples, and enough for R-factor timing (no system behind it).
Experiment random_experiment(Eigen::Index m, Eigen::Index p, Eigen::Index N, std::uint64_t seed);

/// A fixed-seed random system (synthetic::random_system, seed `seed`) simulated over K
/// experiments of N samples with white Gaussian inputs; snr_db = inf gives exact data.
struct SystemData {
  StateSpaceModel truth;
  std::vector<Experiment> experiments;
};
SystemData system_data(Eigen::Index n,
                       Eigen::Index m,
                       Eigen::Index p,
                       Eigen::Index K,
                       Eigen::Index N,
                       double snr_db,
                       std::uint64_t seed);

// Nominal flop counts (README.md, "Flop formulas").
/// Householder QR of a K x r matrix, K >= r (LAPACK's count for dgeqrf): 2 K r^2 - 2 r^3 / 3.
double qr_flops(double K, double r);
/// kGram: lagged correlations 2 K q r (q = m + p) plus Cholesky r^3 / 3.
double gram_flops(double K, double q, double r);
/// Thin SVD with left and right vectors of a rows x cols matrix (Golub-Van Loan, R-SVD):
/// 14 a b^2 + 8 b^3 with a = max(rows, cols), b = min(rows, cols).
double svd_flops(double rows, double cols);
/// identify()'s SVD: the bidiagonalization 4 a b^2 - 4/3 b^3 (dgebrd) plus applying Q to the k
/// leading vectors 4 a b k (dormbr); the bidiagonal stages are O(b^2) and O(b k) and left out.
double leading_svd_flops(double rows, double cols, double k);
/// Joint B/D/x0 normal equations by the modal recursion (modal_gram.hpp), which the benchmark's
/// identified A takes (cond(V) of 2 to 4), per sample with w = n(1+m) real rows: w^2 (dsyrk) +
/// 2 w m (input sums) + 2 w n (output sums) + 2 p n (C~^H y) + 6 w (the complex recursions).
double bd_flops(double samples, double n, double m, double p);
/// DGEMM of n x n by n x n: 2 n^3.
double gemm_flops(double n);

/// The one-minute load average (/proc/loadavg), -1 if unreadable.
double load_average();

/// DGEMM rate (GFLOP/s) of this process at its BLAS thread setting, measured once (best of 3
/// n = 2000 products) on first use; the divisor of every `frac_dgemm` counter.
double dgemm_gflops();

/// Resets the peak resident set (writes "5" to /proc/self/clear_refs, which sets VmHWM to the
/// current VmRSS) and returns the current VmRSS in bytes.
double reset_peak_rss();
/// VmHWM (peak resident set since the last reset) in bytes.
double peak_rss();

/// Adds the counters every benchmark carries: blas_threads, load1 and, for flops > 0 per
/// iteration, GFLOP/s and frac_dgemm (rates over real time; UseRealTime is set everywhere).
void finish(benchmark::State& state, double flops_per_iteration);

/// Peak memory in excess of `rss_before` (from reset_peak_rss()) as counter peak_extra_MiB.
void add_peak_memory(benchmark::State& state, double rss_before);

}  // namespace locoid::bench
