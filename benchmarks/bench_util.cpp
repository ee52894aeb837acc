#include "benchmarks/bench_util.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "reference/ident/blas_threads.hpp"
#include "synthetic/random_system.hpp"

extern "C" {
void dgemm_(const char* transa,
            const char* transb,
            const int* m,
            const int* n,
            const int* k,
            const double* alpha,
            const double* a,
            const int* lda,
            const double* b,
            const int* ldb,
            const double* beta,
            double* c,
            const int* ldc,
            std::size_t,
            std::size_t);
}

namespace locoid::bench {
namespace {

// A kB field of /proc/self/status ("VmHWM:", "VmRSS:") in bytes; -1 if missing.
double status_bytes(const char* field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::size_t length = std::strlen(field);
  while (std::getline(status, line))
    if (line.compare(0, length, field) == 0) return 1024.0 * std::stod(line.substr(length));
  return -1;
}

}  // namespace

bool env_flag(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && std::string(value) == "1";
}

bool full_suite() { return env_flag("LOCOID_BENCH_FULL"); }

Experiment random_experiment(Eigen::Index m, Eigen::Index p, Eigen::Index N, std::uint64_t seed) {
  // xorshift64*: about a nanosecond a value, so 1e7 x 27 values take well under a second.
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ull + 1;
  const auto next = [&x] {
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    const std::uint64_t bits = (x * 0x2545F4914F6CDD1Dull) >> 11;  // 53 random bits
    return static_cast<double>(bits) * 0x1.0p-52 - 1.0;
  };
  Experiment e{Eigen::MatrixXd(m, N), Eigen::MatrixXd(p, N)};
  for (Eigen::Index t = 0; t < N; ++t) {
    for (Eigen::Index i = 0; i < m; ++i) e.u(i, t) = next();
    for (Eigen::Index i = 0; i < p; ++i) e.y(i, t) = next();
  }
  return e;
}

SystemData system_data(Eigen::Index n,
                       Eigen::Index m,
                       Eigen::Index p,
                       Eigen::Index K,
                       Eigen::Index N,
                       double snr_db,
                       std::uint64_t seed) {
  synthetic::SystemSpec system;
  system.n = n;
  system.m = m;
  system.p = p;
  synthetic::ExperimentSpec spec;
  spec.experiments = K;
  spec.samples_min = N;
  spec.samples_max = N;
  spec.snr_db = snr_db;
  synthetic::SyntheticData data = synthetic::random_problem(seed, system, spec);
  return {std::move(data.truth), std::move(data.experiments)};
}

double qr_flops(double K, double r) { return 2 * K * r * r - 2 * r * r * r / 3; }
double gram_flops(double K, double q, double r) { return 2 * K * q * r + r * r * r / 3; }
double svd_flops(double rows, double cols) {
  const double a = std::max(rows, cols), b = std::min(rows, cols);
  return 14 * a * b * b + 8 * b * b * b;
}
double leading_svd_flops(double rows, double cols, double k) {
  const double a = std::max(rows, cols), b = std::min(rows, cols);
  return 4 * a * b * b - 4.0 / 3.0 * b * b * b + 4 * a * b * k;
}
double bd_flops(double samples, double n, double m, double p) {
  const double w = n * (1 + m);
  return samples * (w * w + 2 * w * m + 2 * w * n + 2 * p * n + 6 * w);
}
double gemm_flops(double n) { return 2 * n * n * n; }

double load_average() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
}

double dgemm_gflops() {
  static const double rate = [] {
    const int n = 2000;
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n);
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
    const double one = 1, zero = 0;
    double best = 1e300;
    for (int i = 0; i < 3; ++i) {
      const auto start = std::chrono::steady_clock::now();
      dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n, 1, 1);
      best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return gemm_flops(n) / best / 1e9;
  }();
  return rate;
}

double reset_peak_rss() {
  std::ofstream("/proc/self/clear_refs") << "5";
  return status_bytes("VmRSS:");
}

double peak_rss() { return status_bytes("VmHWM:"); }

void finish(benchmark::State& state, double flops_per_iteration) {
  state.counters["blas_threads"] = blas_threads();
  state.counters["load1"] = load_average();
  if (flops_per_iteration > 0) {
    const double gflop = flops_per_iteration * static_cast<double>(state.iterations()) / 1e9;
    state.counters["GFLOP/s"] = benchmark::Counter(gflop, benchmark::Counter::kIsRate);
    state.counters["frac_dgemm"] =
        benchmark::Counter(gflop / dgemm_gflops(), benchmark::Counter::kIsRate);
  }
}

void add_peak_memory(benchmark::State& state, double rss_before) {
  state.counters["peak_extra_MiB"] = (peak_rss() - rss_before) / (1024.0 * 1024.0);
}

}  // namespace locoid::bench
