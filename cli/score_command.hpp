/// @file
/// `locoid score DATASET MODEL`: similarity-invariant scores of a model file against a dataset
/// file, printed as one JSON object on stdout (DESIGN.md section 6).
///
/// Truth-based scores are null when the dataset has no /truth. Simulation fit uses the model
/// file's own x0 (one per experiment): when the model file holds none the fit keys are null; when
/// it holds a different number than the dataset has experiments, that is an error.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "reference/ident/sample_source.hpp"
#include "reference/io/hdf5_files.hpp"

namespace locoid::cli {

/// The object `locoid score` prints; `dataset_name` and `model_name` name the two in messages and
/// in its `dataset` and `model` keys (the file names, or what the Python package calls them).
/// The samples are read `chunk_samples` at a time (metrics::simulation_fit), so a dataset file
/// (io::DatasetReader) is scored in memory independent of its length.
/// Throws std::invalid_argument when the model does not fit the dataset (m, p, x0 count, x0 size).
nlohmann::json score_json(const SampleSource& dataset,
                          const std::optional<StateSpaceModel>& truth,
                          const io::ModelFile& model,
                          const std::string& dataset_name,
                          const std::string& model_name,
                          Eigen::Index chunk_samples = kDefaultChunkSamples);

/// The same on a dataset in memory (the Python package's score()); its experiments are checked
/// first (shapes, NaN/Inf).
nlohmann::json score_json(const io::DatasetFile& dataset,
                          const io::ModelFile& model,
                          const std::string& dataset_name,
                          const std::string& model_name);

/// Registers `score` on `app`.
void add_score_command(CLI::App& app);

}  // namespace locoid::cli
