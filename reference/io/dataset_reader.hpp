/// @file
/// A dataset file (docs/file_formats.md) read a range of samples at a time by HDF5 hyperslabs, so
/// that identify() never holds more than a chunk of it (docs/scale.md). Works on contiguous and
/// chunked (compressed or not) layouts alike; `locoid synth lti` writes chunked files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "reference/ident/sample_source.hpp"

namespace locoid::io {

/// Opens and checks the file's structure at construction (format, version, /experiments members
/// 0..K-1, the shapes (N, m) and (N, p) of every u and y, the same m and p throughout, p >= 1,
/// N >= 1), reading no samples. /truth and x0 are not read (read_dataset gives them). Throws
/// io::FileError naming the file, the array, the expected and the found shape, with a hint.
/// read() checks finiteness of what it reads and throws FileError naming the sample and channel.
/// read() is serialized by a mutex (the Debian HDF5 library is not thread-safe).
class DatasetReader final : public SampleSource {
 public:
  explicit DatasetReader(const std::filesystem::path& file);
  ~DatasetReader() override;
  DatasetReader(const DatasetReader&) = delete;
  DatasetReader& operator=(const DatasetReader&) = delete;

  std::size_t experiments() const override;
  Eigen::Index inputs() const override;
  Eigen::Index outputs() const override;
  Eigen::Index samples(std::size_t experiment) const override;
  void read(std::size_t experiment,
            Eigen::Index first,
            Eigen::Index count,
            Experiment& out) const override;

  /// Bytes of sample values read so far (8 per float64 value, as converted).
  std::uint64_t bytes_read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace locoid::io
