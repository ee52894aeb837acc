/// @file
/// The vocabulary of `locoid suite`: an implementation under test, a case (ground truth, the runs
/// to make, the thresholds that judge them) and what one case produced.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reference/ident/identify.hpp"

namespace locoid::cli {

/// An identifier the suite can run. `reference` calls locoid::identify; later implementations
/// (an external command, SLICOT) provide the same call and are scored the same way.
struct Implementation {
  std::string name;
  std::function<IdentifyResult(std::span<const Experiment>, const IdentifyOptions&)> identify;
};

/// The built-in reference implementation.
Implementation reference_implementation();

/// One identification inside a case and what it scored.
struct RunRecord {
  std::string label;  ///< e.g. "multi", "concatenated", "N=500 rep=1"
  Eigen::Index order = 0, block_rows = 0;
  std::string status, message;
  Eigen::VectorXd singular_values;
  StageTimes seconds;
  nlohmann::json scores;  ///< scores_json of the run
};

/// What a case produced for one implementation. `scores` holds the values thresholds judge.
struct CaseOutcome {
  std::map<std::string, double> scores;
  std::vector<RunRecord> runs;
};

/// score must lie in [min, max]; an absent bound is not checked. A missing or NaN score fails.
struct Threshold {
  std::string score;
  std::optional<double> min, max;
};

/// One entry of the battery. `run` must be deterministic (fixed seeds).
struct SuiteCase {
  std::string name;   ///< unique, "group/detail"; --cases matches it
  std::string group;  ///< exactness, consistency, multi-dataset, order-selection, ...
  std::string description;
  bool quick = false;  ///< part of `locoid suite --quick`
  nlohmann::json parameters;
  std::vector<Threshold> thresholds;
  std::vector<std::string> reported;  ///< scores shown beside the judged ones, never judged
  std::function<CaseOutcome(const Implementation&)> run;
};

}  // namespace locoid::cli
