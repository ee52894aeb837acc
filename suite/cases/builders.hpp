/// @file
/// Building blocks of the built-in cases (suite/cases/*.cpp): a ground-truth problem, one
/// identification of it scored against the truth, and a case made of several such variants.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "suite/case.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::suite {

inline constexpr double kNoNoise = std::numeric_limits<double>::infinity();

/// A ground-truth system and the experiments drawn from it.
struct Problem {
  StateSpaceModel truth;
  synthetic::SyntheticData data;
};

/// The system comes from `system_seed`, the experiments (inputs, x0, noise) from `data_seed`, so
/// that a sweep can redraw the data of one fixed system.
Problem make_problem(std::uint64_t system_seed,
                     std::uint64_t data_seed,
                     const synthetic::SystemSpec& system,
                     const synthetic::ExperimentSpec& spec);

/// One identification of a case: a label (prefix of its scores), options and the data it gets.
/// Call sites name the fields: `{.label = "multi", .options = with_order(4)}`.
struct Variant {
  std::string label = {};  ///< empty: the scores carry no prefix
  IdentifyOptions options = {};
  bool concatenate = false;  ///< identify from one concatenated record instead of K experiments
};

IdentifyOptions with_order(Eigen::Index order);

/// True when `options` asks for more than the order and block rows (see
/// SuiteCase::reference_only).
bool uses_reference_only_options(const IdentifyOptions& options);

/// Runs one variant on `experiments`, scores it against the truth (when given) on the data it
/// was given, and adds its scores (prefixed "label.") to `scores`.
RunRecord run_variant(const Implementation& implementation,
                      const std::optional<StateSpaceModel>& truth,
                      std::span<const Experiment> experiments,
                      const Variant& variant,
                      std::map<std::string, double>& scores);

/// run_variant on a problem (its truth, its experiments or their concatenation), with the run's
/// SNR recorded.
RunRecord run_variant(const Implementation& implementation,
                      const Problem& problem,
                      const Variant& variant,
                      double snr_db,
                      std::map<std::string, double>& scores);

nlohmann::json system_json(std::uint64_t seed,
                           const synthetic::SystemSpec& system,
                           const synthetic::ExperimentSpec& spec);
nlohmann::json options_json(const IdentifyOptions& options);

/// Adds scores computed from the variants' scores (e.g. a ratio of two errors).
using DeriveScores = std::function<void(std::map<std::string, double>&)>;

/// What variants_case needs, by name (call sites use designated initializers).
struct CaseSpec {
  std::string name;   ///< "group/detail", unique in the battery
  std::string group;  ///< the part of `name` before the '/'
  std::string description;
  bool quick = false;      ///< part of `locoid suite --quick`
  std::uint64_t seed = 0;  ///< draws both the system and its experiments (make_problem)
  synthetic::SystemSpec system;
  synthetic::ExperimentSpec experiments;
  std::vector<Variant> variants;  ///< identified in this order, each from the same problem
  std::vector<Threshold> thresholds;
  std::vector<std::string> reported = {};  ///< shown beside the judged scores, never judged
  DeriveScores derive = {};                ///< adds scores computed from the variants' scores
};

/// A case that identifies each variant from the same problem, then applies `derive` (if any).
/// reference_only follows from the variants' options; on noise-free data every variant that
/// identifies the K experiments as given is compared with the reference (compared_runs) and
/// judged against kAgreementTolerance.
SuiteCase variants_case(CaseSpec spec);

/// Two correct implementations on noise-free data agree to rounding error amplified by the
/// conditioning of the least-squares steps: measured 1.2e-15 .. 4.4e-15 between SLICOT and the
/// reference on every noise-free case of the battery; 1e-8 is the bar, far above that
/// and far below any real disagreement (a wrong B or D is O(1), a perturbed D by 1e-3 gives
/// ~1e-3: tests/suite/runner_test.cpp).
inline constexpr double kAgreementTolerance = 1e-8;

synthetic::SystemSpec system_spec(Eigen::Index n, Eigen::Index m, Eigen::Index p);
synthetic::ExperimentSpec experiment_spec(Eigen::Index k,
                                          Eigen::Index samples_min,
                                          Eigen::Index samples_max,
                                          double snr_db = kNoNoise);

Threshold at_most(std::string score, double max);
Threshold at_least(std::string score, double min);

}  // namespace locoid::suite
