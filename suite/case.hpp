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
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/ident/identify.hpp"

namespace locoid::suite {

/// How one identification (a run) or one implementation's whole case ended. An implementation's
/// case ends as its worst run (the order below), or kFailed / kInternalError when the case
/// itself threw outside a run.
enum class RunEnd {
  kCompleted,  ///< a model came back (whatever its status says)
  kFailed,     ///< no model: bad data, a failed external command, a SLICOT INFO (a user/data error)
  kTimedOut,   ///< an external command ran past --impl-timeout and was killed
  /// A std::logic_error that is not a std::invalid_argument: a bug in locoid, reported as
  /// "internal error: ... (please report)"; `locoid suite` then exits with code 3.
  kInternalError,
};

/// "completed", "failed", "timed_out", "internal_error" (results.json's `end`).
const char* to_string(RunEnd end);

/// What an implementation's `identify` throws when a command gave no model (external
/// implementations): the message, whether the time limit ended it, and, when --keep-failed kept
/// its files, the command that reruns it and the directory that holds its dataset and model.
class RunError : public std::runtime_error {
 public:
  RunError(const std::string& what, bool killed_at_limit, std::string rerun, std::string kept)
      : std::runtime_error(what),
        timed_out(killed_at_limit),
        rerun_command(std::move(rerun)),
        kept_dir(std::move(kept)) {}
  bool timed_out;
  std::string rerun_command;  ///< empty unless the files were kept
  std::string kept_dir;       ///< empty unless the files were kept
};

/// Seconds per identification stage (io::kStageNames: hankel, rfactor, svd, ac, bd, x0,
/// stability, total) as the implementation reported them: all of them for the built-ins, a model
/// file's `seconds_<stage>` attributes for the others. A stage not reported is absent (null in
/// results.json), never 0.
using StageSeconds = std::map<std::string, double>;

/// What singular values an implementation reports when it does not say (a model file without
/// `singular_values_of`): those of PO-MOESP's L32 block, as the reference and SLICOT's IB01AD
/// (METH = M) compute them, and as SLICOT's DaISy results publish them.
inline constexpr const char* kPoMoespSingularValues = "po-moesp";

/// One identification as the suite sees it: the result, and what the implementation itself said
/// about it, which the suite keeps beside its own measurements (docs/results_schema.md).
struct Identification {
  IdentifyResult result;
  /// The status as the implementation spelled it: to_string(result.status) for the built-ins,
  /// a model file's own `status` attribute verbatim (e.g. "ill-conditioned"), or "success" when
  /// the file has none. `message` likewise (result.message, or the file's `message`).
  std::string status = "success";
  std::string message;
  /// "implementation" (a built-in's own status), "model_file" (the file's `status`), "none" (the
  /// file has no `status`: the command exited 0 with a valid model, so "success" is assumed).
  std::string status_source = "implementation";
  /// The implementation's own identification time: a model file's `seconds`, a built-in's
  /// stage timer; nullopt when it gives none (the run's wall time is used then).
  std::optional<double> seconds;
  std::string seconds_source;          ///< "model_file" or "implementation" with `seconds`
  std::optional<double> wall_seconds;  ///< an external command's wall time, start-up included
  StageSeconds stage_seconds;          ///< the stages the implementation timed
  /// The matrix the singular values are of (a model file's `singular_values_of`, else
  /// kPoMoespSingularValues) and the method the implementation names (`method`; may be empty).
  std::string singular_values_of = kPoMoespSingularValues;
  std::string method;
};

/// An identifier the suite can run: `reference` (locoid::identify), `slicot` (built in) and
/// external commands (implementations/external.hpp). Every one is scored the same way.
/// Implementations other than the reference honour only IdentifyOptions::order and block_rows
/// (0: their own choice); cases that need more are marked reference_only.
/// `identify` throws when it cannot give a model (a RunError for a failed external command; a
/// std::logic_error other than std::invalid_argument is an internal error). run_variant
/// (cases/builders.hpp) records that run as failed and the case goes on with its other runs.
struct Implementation {
  std::string name;
  std::function<Identification(std::span<const Experiment>, const IdentifyOptions&)> identify;
  std::string command;  ///< the command template of an external implementation, else empty
  /// Returns and clears what the implementation wrote on stderr since the last call (external
  /// commands); empty function for the built-ins.
  std::function<std::string()> take_stderr;
};

/// One identification inside a case and what it scored.
struct RunRecord {
  std::string label;  ///< e.g. "multi", "concatenated", "N=500 rep=1"
  Eigen::Index order = 0, block_rows = 0;
  /// Identification::status and status_source; "failed", "timed_out" or "internal_error" (source
  /// "suite") for a run that gave no model.
  std::string status = "success";
  std::string status_source = "implementation";
  std::string message;  ///< the implementation's message, or why the run gave no model
  RunEnd end = RunEnd::kCompleted;
  std::string rerun_command, kept_dir;  ///< a failed run whose files --keep-failed kept
  Eigen::VectorXd singular_values;
  std::string singular_values_of = kPoMoespSingularValues;  ///< Identification's
  std::string method;                                       ///< Identification's
  StageSeconds stage_seconds;
  /// The identification time: Identification::seconds where the implementation gives one
  /// (seconds_source "model_file" / "implementation"), else the wall time ("wall").
  double identify_seconds = 0;
  std::string seconds_source = "wall";
  double wall_seconds = 0;      ///< an external command's wall time, else the identify call's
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
  /// Files for suite::run to write beside results.json: path relative to its folder -> contents
  /// (e.g. the synthesized BVH that plots.synthesis points at).
  std::map<std::string, std::string> files;
  /// Scores that do not measure, for this implementation, what the threshold judges (e.g.
  /// singular values of another matrix than the published ones): score -> why. They stay in
  /// `scores` and are shown, marked "not comparable", but their thresholds are not judged.
  std::map<std::string, std::string> not_comparable;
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
  /// What a score measures where its meaning depends on the implementation (which matrix's
  /// singular values, a fit with which x0): score -> text, in results.json and the report.
  std::map<std::string, std::string> measures;
  std::function<CaseOutcome(const Implementation&)> run;
};

}  // namespace locoid::suite
