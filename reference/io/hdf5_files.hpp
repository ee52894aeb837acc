/// @file
/// HDF5 dataset and model files (DESIGN.md section 4). The only code that knows the HDF5 layout.
/// Matrices are stored row-major (C order) as h5py and MATLAB users expect: a u of m x N samples in
/// memory is the (N, m) dataset `u` on disk. Every read is validated; every write is atomic.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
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
  std::vector<std::optional<Eigen::VectorXd>> x0;  ///< per experiment, when stored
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
DatasetFile read_dataset(const std::filesystem::path& file);
void write_dataset(const std::filesystem::path& file, const DatasetFile& dataset);

ModelFile read_model(const std::filesystem::path& file);
void write_model(const std::filesystem::path& file, const ModelFile& model);

}  // namespace locoid::io
