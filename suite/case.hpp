/// @file
/// The vocabulary of the validation suite (locoid::suite, `locoid suite`): an implementation under
/// test, a case (ground truth, the runs to make, the thresholds that judge them) and what one case
/// produced.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/ident/identify.hpp"

namespace locoid::suite {

/// An identifier the suite can run: `reference` (locoid::identify), `slicot` (built in) and
/// external commands (implementations/external.hpp). Every one is scored the same way.
/// Implementations other than the reference honour only IdentifyOptions::order and block_rows
/// (0: their own choice); cases that need more are marked reference_only.
/// `identify` throws when it cannot give a model (the runner records that case as failed; a
/// std::logic_error other than std::invalid_argument as an internal error, runner.hpp).
struct Implementation {
  std::string name;
  std::function<IdentifyResult(std::span<const Experiment>, const IdentifyOptions&)> identify;
  std::string command;  ///< the command template of an external implementation, else empty
  /// Returns and clears what the implementation wrote on stderr since the last call (external
  /// commands); empty function for the built-ins.
  std::function<std::string()> take_stderr;
};

/// One identification inside a case and what it scored.
struct RunRecord {
  std::string label;  ///< e.g. "multi", "concatenated", "N=500 rep=1"
  Eigen::Index order = 0, block_rows = 0;
  IdentifyStatus status = IdentifyStatus::kSuccess;  ///< written as to_string(status)
  std::string message;
  Eigen::VectorXd singular_values;
  StageTimes seconds;
  metrics::ModelScores scores;  ///< the run's model against the truth and data
  bool has_fit =
      false;  ///< scores.fit was computed (the implementation gave one x0 per experiment)
  std::optional<Eigen::Index> samples;           ///< N per experiment, where the case sweeps N
  std::optional<double> snr_db;                  ///< where known (inf: noise-free)
  Eigen::VectorXcd poles_true, poles_estimated;  ///< eigenvalues of A; empty when unknown
  std::optional<StabilityReport> stability;      ///< when a stability step ran
  StateSpaceModel model;  ///< the identified model (not written; compared across implementations)
};

/// What a case produced for one implementation. `scores` holds the values thresholds judge.
struct CaseOutcome {
  std::map<std::string, double> scores;
  std::vector<RunRecord> runs;
  nlohmann::json plots;  ///< free-form data for the report (docs/results_schema.md), or null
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
  /// Uses options only the reference has (eq. 11, x0 by eq. 16, stability methods, the order
  /// rule, R factor strategies, D = 0, mean removal): other implementations skip the case.
  bool reference_only = false;
  /// Runs whose label is listed get the score "<label>.markov_rel_diff_to_reference" ("" gives
  /// the unprefixed "markov_rel_diff_to_reference"): the relative Markov difference between this
  /// implementation's model and the reference's (0 for the reference itself). Set on noise-free
  /// runs, where every correct implementation finds the same system.
  std::vector<std::string> compared_runs;
  nlohmann::json parameters;
  std::vector<Threshold> thresholds;
  std::vector<std::string> reported;  ///< scores shown beside the judged ones, never judged
  std::function<CaseOutcome(const Implementation&)> run;
};

}  // namespace locoid::suite
