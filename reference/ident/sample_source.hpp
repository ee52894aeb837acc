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
  /// The whole of one experiment when the source already holds it in memory as read() would
  /// give it (u m x N_j, y p x N_j), so that a read of all its samples needs no copy
  /// (read_range); nullptr when it must be read (a file).
  virtual const Experiment* whole(std::size_t /*experiment*/) const { return nullptr; }
};

/// Experiments already in memory (the span must outlive the source). read() copies the range;
/// whole() gives the record itself.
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
  /// nullptr for an output-only record stored with a 0 x 0 u (read() gives 0 x N_j).
  const Experiment* whole(std::size_t experiment) const override;

 private:
  std::span<const Experiment> experiments_;
};

/// Another source's experiments, every call passed on to it, except whole(): a derived class
/// overrides read() to change or watch what is read (the centred data of --remove-mean, the
/// samples counted for a progress display), and a record taken whole would bypass it.
class ForwardingSource : public SampleSource {
 public:
  explicit ForwardingSource(const SampleSource& data) : data_(data) {}
  std::size_t experiments() const override { return data_.experiments(); }
  Eigen::Index inputs() const override { return data_.inputs(); }
  Eigen::Index outputs() const override { return data_.outputs(); }
  Eigen::Index samples(std::size_t experiment) const override { return data_.samples(experiment); }
  void read(std::size_t experiment,
            Eigen::Index first,
            Eigen::Index count,
            Experiment& out) const override {
    data_.read(experiment, first, count, out);
  }

 private:
  const SampleSource& data_;
};

/// Samples first .. first + count - 1 of one experiment: the source's own record when the range
/// is all of one it holds in memory (SampleSource::whole: no copy), else read into `buffer`.
/// The reference is valid while the source and the buffer are, until the buffer is read again.
const Experiment& read_range(const SampleSource& source,
                             std::size_t experiment,
                             Eigen::Index first,
                             Eigen::Index count,
                             Experiment& buffer);

/// Calls body(piece, first) for consecutive pieces of at most `chunk` samples covering samples
/// first .. last - 1 of one experiment; a buffer is reused between calls (read_range: a record
/// in memory that fits in one chunk is passed as it is).
template <typename Body>
void for_each_chunk(const SampleSource& source,
                    std::size_t experiment,
                    Eigen::Index first,
                    Eigen::Index last,
                    Eigen::Index chunk,
                    const Body& body) {
  Experiment buffer;
  for (Eigen::Index t = first; t < last; t += chunk) {
    const Eigen::Index count = std::min(chunk, last - t);
    body(read_range(source, experiment, t, count, buffer), t);
  }
}

/// Every experiment read whole into memory (for the stages that need it: dense QR, the order
/// validation's folds).
std::vector<Experiment> read_all(const SampleSource& source);

}  // namespace locoid
