/// @file
/// HDF5 dataset and model files (../shared/DESIGN.md section 4). The only code that knows the HDF5
/// layout. Matrices are stored row-major (C order) as h5py and MATLAB users expect: a u of m x N
/// samples in memory is the (N, m) dataset `u` on disk. Every read is validated; every write is
/// atomic.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "reference/ident/state_space.hpp"

namespace locoid::io {

/// A scalar HDF5 attribute.
using AttributeValue = std::variant<std::int64_t, double, std::string>;
using Attributes = std::map<std::string, AttributeValue>;

/// root attrs format = "locoid-dataset", version = 1, optional dt; /experiments/000/{u,y[,x0]};
/// optional /truth/{A,B,C,D} with its attributes (seed, snr_db, ...).
struct DatasetFile {
  std::vector<Experiment> experiments;
  /// per experiment, when stored. read_dataset gives one entry per experiment (nullopt where
  /// none is stored); write_dataset accepts that or an empty vector (no x0 at all).
  std::vector<std::optional<Eigen::VectorXd>> x0;
  std::optional<double> dt;
  std::optional<StateSpaceModel> truth;
  Attributes truth_attributes;
};

/// root attrs format = "locoid-model", version = 1, implementation, seconds; /model/{A,B,C,D},
/// /model/x0/000..., /model/singular_values, optional /model/operating_point/{u_mean,y_mean};
/// `attributes` are written on /model (order, block_rows, status, solver reports, ...).
struct ModelFile {
  StateSpaceModel model;
  std::vector<Eigen::VectorXd> x0;  ///< may be empty (another implementation gave none)
  Eigen::VectorXd singular_values;  ///< may be empty
  std::string implementation = "reference";
  double seconds = 0;
  OperatingPoint operating_point;
  Attributes attributes;
};

/// Throws io::FileError (a std::runtime_error) naming the file, the path inside it, what was
/// expected and what was found, plus a hint.
///
/// Reading checks the whole contract of docs/file_formats.md: groups, ranks, shapes, consistent m
/// and p across experiments, truth and x0 shapes against the data, finite values, `format` and
/// `version`. Float datasets of any precision (float32, float16, big-endian) are converted to
/// double; integer, string and other datasets are rejected. Experiment (and x0) members must be
/// named by decimal indices, are ordered numerically, and must be exactly 0..K-1.
/// Writing checks the same contract first (nothing is created if it fails), then writes
/// atomically: a temporary file in the same directory, renamed over `file` only on success.
DatasetFile read_dataset(const std::filesystem::path& file);
void write_dataset(const std::filesystem::path& file, const DatasetFile& dataset);

/// A dataset file's /truth without reading its samples (for scoring a file read chunk by chunk,
/// io::DatasetReader): nullopt when it has none. Checks its shapes against m and p (those of the
/// experiments' u and y) and its values, as read_dataset does. Throws io::FileError.
std::optional<StateSpaceModel> read_truth(const std::filesystem::path& file,
                                          Eigen::Index m,
                                          Eigen::Index p);

/// One experiment of a dataset written by write_dataset_by_experiment.
struct ExperimentRecord {
  Experiment experiment;
  std::optional<Eigen::VectorXd> x0;
};

/// Writes a dataset file holding `count` experiments, asking make(j) for each in turn, so that
/// only one experiment is in memory at a time; `header` gives dt, truth and its attributes (its
/// experiments and x0 are ignored). u and y are HDF5-chunked by chunk_rows samples, so that
/// DatasetReader's hyperslabs touch only the chunks they need, and gzip-compressed at gzip_level
/// (1-9; 0: not compressed). The same checks as write_dataset (each experiment against the
/// first's m and p, and against the truth), the same atomic write.
void write_dataset_by_experiment(const std::filesystem::path& file,
                                 const DatasetFile& header,
                                 std::size_t count,
                                 const std::function<ExperimentRecord(std::size_t)>& make,
                                 Eigen::Index chunk_rows,
                                 int gzip_level = 0);

ModelFile read_model(const std::filesystem::path& file);
void write_model(const std::filesystem::path& file, const ModelFile& model);

}  // namespace locoid::io
