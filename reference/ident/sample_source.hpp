/// @file
/// Experiments read a range of samples at a time (docs/scale.md). Every stage of identify() that
/// touches the data (the lagged correlations, the streaming QR, the B/D/x0 least squares, the fit
/// check) walks the records in chunks, so peak memory is O(r^2 + r chunk + model) whatever the
/// length N: the whole record is never needed at once. A source is either data already in memory
/// (MemorySource) or a file read by HDF5 hyperslabs (io::DatasetReader, reference/io).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid {

/// Samples per chunk when the caller does not choose: 65536 samples of the (m, p) = (3, 24)
/// chains are 14 MiB, and the correlations' GEMMs stay in their level-3 regime (K >> r).
constexpr Eigen::Index kDefaultChunkSamples = 65536;

/// A set of experiments with the same m and p, read a range of samples at a time.
class SampleSource {
 public:
  virtual ~SampleSource() = default;
  virtual std::size_t experiments() const = 0;
  virtual Eigen::Index inputs() const = 0;                         ///< m (0 for output-only data)
  virtual Eigen::Index outputs() const = 0;                        ///< p
  virtual Eigen::Index samples(std::size_t experiment) const = 0;  ///< N_j
  /// Samples first .. first + count - 1 of one experiment: out.u is m x count, out.y p x count.
  /// Safe to call from several threads at once. Throws (naming the experiment, sample and
  /// channel) on values that are not finite. Precondition: 0 <= first, first + count <= N_j.
  virtual void read(std::size_t experiment,
                    Eigen::Index first,
                    Eigen::Index count,
                    Experiment& out) const = 0;
};

/// Experiments already in memory (the span must outlive the source). read() copies the range.
class MemorySource final : public SampleSource {
 public:
  explicit MemorySource(std::span<const Experiment> experiments) : experiments_(experiments) {}
  std::size_t experiments() const override { return experiments_.size(); }
  Eigen::Index inputs() const override { return experiments_.front().u.rows(); }
  Eigen::Index outputs() const override { return experiments_.front().y.rows(); }
  Eigen::Index samples(std::size_t experiment) const override {
    return experiments_[experiment].samples();
  }
  void read(std::size_t experiment,
            Eigen::Index first,
            Eigen::Index count,
            Experiment& out) const override;

 private:
  std::span<const Experiment> experiments_;
};

/// Calls body(piece, first) for consecutive pieces of at most `chunk` samples covering samples
/// first .. last - 1 of one experiment; `piece` is reused between calls.
template <typename Body>
void for_each_chunk(const SampleSource& source,
                    std::size_t experiment,
                    Eigen::Index first,
                    Eigen::Index last,
                    Eigen::Index chunk,
                    const Body& body) {
  Experiment piece;
  for (Eigen::Index t = first; t < last; t += chunk) {
    const Eigen::Index count = std::min(chunk, last - t);
    source.read(experiment, t, count, piece);
    body(static_cast<const Experiment&>(piece), t);
  }
}

/// Every experiment read whole into memory (for the stages that need it: dense QR, the order
/// validation's folds).
std::vector<Experiment> read_all(const SampleSource& source);

}  // namespace locoid
