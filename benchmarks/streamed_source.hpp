/// @file
/// A synthetic dataset that is never held in memory: each read() makes the samples it is asked
/// for, so identify() can be timed over N = 1e4 ... 1e7 samples (and more) with memory that shows
/// only what identify() itself holds (the N sweep, scaling_benchmark.cpp).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <vector>

#include "reference/ident/sample_source.hpp"

namespace locoid::bench {

/// K experiments of N samples of a fixed-seed stable random system (synthetic::random_system)
/// driven by white inputs, with white output noise at snr_db per channel (set from the noise-free
/// output of the first experiment's first samples). Inputs and noise are a counter-based hash of
/// (seed, experiment, sample, channel), so any range can be made on its own; the state at every
/// kCheckpointSamples-th sample is kept (n doubles each), so a read simulates at most that many
/// samples before its range. Reads from several threads at once are safe.
class StreamedSource final : public SampleSource {
 public:
  static constexpr Eigen::Index kCheckpointSamples = 8192;

  StreamedSource(Eigen::Index n,
                 Eigen::Index m,
                 Eigen::Index p,
                 std::size_t experiments,
                 Eigen::Index samples,
                 double snr_db,
                 std::uint64_t seed);

  std::size_t experiments() const override { return checkpoints_.size(); }
  Eigen::Index inputs() const override { return truth_.inputs(); }
  Eigen::Index outputs() const override { return truth_.outputs(); }
  Eigen::Index samples(std::size_t) const override { return samples_; }
  void read(std::size_t experiment,
            Eigen::Index first,
            Eigen::Index count,
            Experiment& out) const override;

  const StateSpaceModel& truth() const { return truth_; }
  /// Bytes of samples handed out so far (8 per value), as io::DatasetReader counts them.
  std::uint64_t bytes_read() const { return bytes_.load(); }
  /// Seconds spent in read() so far (making the samples), summed over threads: the part of a
  /// benchmark's time that a file would spend reading instead.
  double read_seconds() const { return static_cast<double>(read_ns_.load()) * 1e-9; }

 private:
  // u of samples first .. first + count - 1 of one experiment.
  Eigen::MatrixXd inputs_at(std::size_t experiment, Eigen::Index first, Eigen::Index count) const;

  StateSpaceModel truth_;
  Eigen::Index samples_;
  std::uint64_t seed_;
  Eigen::VectorXd noise_std_;                              // per output channel
  std::vector<std::vector<Eigen::VectorXd>> checkpoints_;  // [experiment][sample / kCheckpoint]
  mutable std::atomic<std::uint64_t> bytes_{0}, read_ns_{0};
};

}  // namespace locoid::bench
