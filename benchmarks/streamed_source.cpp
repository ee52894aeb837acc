#include "benchmarks/streamed_source.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "synthetic/random_system.hpp"

namespace locoid::bench {
namespace {

// splitmix64's finalizer: a good 64-bit mix of a counter, so that value (stream, index) needs no
// state (Steele, Lea and Flood 2014).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A standard normal value for (stream, index), by Box-Muller from two hashed uniforms.
double normal(std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t a = mix(stream ^ mix(2 * index)), b = mix(stream ^ mix(2 * index + 1));
  const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
  const double u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// The stream of one experiment's inputs or noise.
std::uint64_t stream_id(std::uint64_t seed, std::size_t experiment, std::uint64_t kind) {
  return mix(mix(seed) ^ mix(static_cast<std::uint64_t>(experiment) * 2 + kind));
}

}  // namespace

StreamedSource::StreamedSource(Eigen::Index n,
                               Eigen::Index m,
                               Eigen::Index p,
                               std::size_t experiments,
                               Eigen::Index samples,
                               double snr_db,
                               std::uint64_t seed)
    : samples_(samples), seed_(seed), checkpoints_(experiments) {
  synthetic::SystemSpec spec;
  spec.n = n;
  spec.m = m;
  spec.p = p;
  std::mt19937_64 rng(seed);
  truth_ = synthetic::random_system(rng, spec);
  // The noise level from the first experiment's noise-free output (at most 1e4 samples).
  noise_std_ = Eigen::VectorXd::Zero(p);
  // One pass per experiment: the states at the checkpoints (from x0 = 0).
  for (std::size_t j = 0; j < experiments; ++j) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (Eigen::Index t = 0; t < samples; t += kCheckpointSamples) {
      checkpoints_[j].push_back(x);
      const Eigen::Index count = std::min(kCheckpointSamples, samples - t);
      const Eigen::MatrixXd y = simulate_continue(truth_, inputs_at(j, t, count), x);
      if (j == 0 && t == 0 && std::isfinite(snr_db))
        noise_std_ = (y.rowwise().squaredNorm() / static_cast<double>(count)).cwiseSqrt() *
                     std::pow(10.0, -snr_db / 20.0);
    }
  }
}

Eigen::MatrixXd StreamedSource::inputs_at(std::size_t experiment,
                                          Eigen::Index first,
                                          Eigen::Index count) const {
  const Eigen::Index m = truth_.inputs();
  const std::uint64_t stream = stream_id(seed_, experiment, 0);
  Eigen::MatrixXd u(m, count);
  for (Eigen::Index t = 0; t < count; ++t)
    for (Eigen::Index i = 0; i < m; ++i)
      u(i, t) = normal(stream, static_cast<std::uint64_t>((first + t) * m + i));
  return u;
}

void StreamedSource::read(std::size_t experiment,
                          Eigen::Index first,
                          Eigen::Index count,
                          Experiment& out) const {
  const auto start_time = std::chrono::steady_clock::now();
  // Simulate from the checkpoint at or before `first`; the samples before it are dropped.
  const Eigen::Index start = first / kCheckpointSamples * kCheckpointSamples;
  Eigen::VectorXd x =
      checkpoints_[experiment][static_cast<std::size_t>(start / kCheckpointSamples)];
  if (start < first) simulate_continue(truth_, inputs_at(experiment, start, first - start), x);
  out.u = inputs_at(experiment, first, count);
  out.y = simulate_continue(truth_, out.u, x);
  const Eigen::Index p = truth_.outputs();
  const std::uint64_t stream = stream_id(seed_, experiment, 1);
  for (Eigen::Index t = 0; t < count; ++t)
    for (Eigen::Index i = 0; i < p; ++i)
      out.y(i, t) +=
          noise_std_(i) * normal(stream, static_cast<std::uint64_t>((first + t) * p + i));
  bytes_ += static_cast<std::uint64_t>(out.u.size() + out.y.size()) * sizeof(double);
  read_ns_ += static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::steady_clock::now() - start_time)
                                             .count());
}

}  // namespace locoid::bench
