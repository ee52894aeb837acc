/// @file
/// `score`: the similarity-invariant scores of a model against a dataset (DESIGN.md section 6),
/// each given as a file or in memory. What `locoid score` (cli/) prints and locoid.score (python/)
/// returns.
///
/// Truth-based scores are empty when the dataset has no /truth. Simulation fit uses the model's
/// own x0 (one per experiment): when the model holds none the fit is empty; when it holds a
/// different number than the dataset has experiments, that is an error.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>

#include "metrics/model_scores.hpp"
#include "reference/io/hdf5_files.hpp"

namespace locoid::app {

struct ScoreRequest {
  /// A dataset file (read chunk_samples at a time: memory independent of its length) or a
  /// dataset in memory (its experiments checked first: shapes, NaN/Inf).
  std::variant<std::string, io::DatasetFile> dataset = {};
  std::variant<std::string, io::ModelFile> model = {};  ///< a model file or a model in memory
  /// What messages and the result call the dataset and the model given in memory (a file is
  /// called by its name).
  std::string dataset_name = "dataset", model_name = "model";
  Eigen::Index chunk_samples = kDefaultChunkSamples;
};

struct ScoreResult {
  metrics::ModelScores scores = {};
  bool has_fit = false;                  ///< the model held x0: scores.fit is the simulation fit
  std::string dataset = {}, model = {};  ///< the names of the two
  std::string implementation = {};       ///< the model's
  Eigen::Index order = 0;                ///< the model's
  std::optional<Eigen::Index> truth_order = {};  ///< the truth's, when the dataset has one
  std::size_t experiments = 0;

  /// The object `locoid score` prints (README, "locoid score"; the keys of
  /// suite/results/score_json.hpp and dataset, model, implementation, order, true_order,
  /// experiments).
  nlohmann::json to_json() const;
};

/// Reads what is given as a file (the dataset first: its errors come first) and scores. Throws
/// std::invalid_argument when the model does not fit the dataset (m, p, x0 count, x0 size), the
/// dataset has no experiments or --chunk-samples is not positive; io::FileError for a bad file.
ScoreResult run_score(const ScoreRequest& request);

}  // namespace locoid::app
