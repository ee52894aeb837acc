// Real records from DaISy (../shared/data/daisy, PROVENANCE.md) with SLICOT's published results
// (reference_results/slicot_ib01_octave-forge: IB01AD singular values, IB01BD's A, B, C, D,
// IB01CD's x0). Models are compared through what is similarity invariant: the singular values of
// the MOESP block and the simulation fit from each implementation's own x0.

#include "reference/io/daisy.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "metrics/model_scores.hpp"
#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;

/// One DaISy table and the deck SLICOT's published run used on it.
struct DaisyRecord {
  std::string name;              ///< the case name after "daisy/"
  std::string table, published;  ///< file under daisy/, prefix under reference_results
  Eigen::Index first_input, inputs, first_output, outputs;  ///< 0-based table columns
  Eigen::Index block_rows, order;  ///< SLICOT's deck (IB01AD_*.dat, *_sident.dia)
  double max_sval_rel_diff;        ///< see the comments in add_daisy_cases
  bool quick;
};

/// SLICOT's published model of a record and its x0.
struct Published {
  StateSpaceModel model;
  Eigen::VectorXd x0;
};

Published read_published_model(const fs::path& dir, const std::string& prefix) {
  const fs::path sident = dir / (prefix + "_sident.dia");
  Published p;
  p.model = {io::read_diary_matrix(sident, "A"),
             io::read_diary_matrix(sident, "B"),
             io::read_diary_matrix(sident, "C"),
             io::read_diary_matrix(sident, "D")};
  p.x0 = io::read_diary_matrix(dir / (prefix + "_findBD.dia"), "x0");
  // The diary reader takes the first block of a name; check that it makes a model at all.
  validate_model(p.model, sident.string());
  if (p.x0.size() != p.model.states())
    throw std::invalid_argument(prefix + "_findBD.dia: x0 has " + std::to_string(p.x0.size()) +
                                " entries, the published A is " + std::to_string(p.model.states()) +
                                " x " + std::to_string(p.model.states()));
  return p;
}

Experiment read_record(const fs::path& file, const DaisyRecord& r) {
  const Eigen::MatrixXd table = io::read_numeric_table(file);
  if (table.cols() < std::max(r.first_input + r.inputs, r.first_output + r.outputs))
    throw std::runtime_error(
        file.string() + ": expected at least " +
        std::to_string(std::max(r.first_input + r.inputs, r.first_output + r.outputs)) +
        " columns, found " + std::to_string(table.cols()) +
        " (hint: the DaISy file is not the one PROVENANCE.md describes)");
  return {table.middleCols(r.first_input, r.inputs).transpose(),
          table.middleCols(r.first_output, r.outputs).transpose()};
}

SuiteCase daisy_case(const DaisyRecord& r, const fs::path& daisy_dir) {
  const fs::path table = daisy_dir / r.table;
  const fs::path published_dir = daisy_dir / "reference_results/slicot_ib01_octave-forge";
  // Read once here: a published file that cannot be read drops only the comparison that needs
  // it, and says why in the case's parameters.
  const Eigen::VectorXd published_sv =
      io::read_diary_matrix(published_dir / (r.published + "_order.dia"), "sval");
  std::optional<Published> published;
  std::string published_error;
  try {
    published = read_published_model(published_dir, r.published);
  } catch (const std::exception& e) {
    published_error = e.what();
  }
  SuiteCase c;
  c.name = "daisy/" + r.name;
  c.group = "daisy";
  c.description = "DaISy " + r.table + " (real data), s = " + std::to_string(r.block_rows) +
                  ", n = " + std::to_string(r.order) +
                  " as in SLICOT's published deck: singular values and simulation fit against "
                  "SLICOT's published results";
  c.quick = r.quick;
  Variant v{.options = with_order(r.order)};
  v.options.block_rows = r.block_rows;
  c.parameters = {{"file", table.string()},
                  {"published", (published_dir / r.published).string() + "_*.dia"},
                  {"inputs", r.inputs},
                  {"outputs", r.outputs}};
  if (!published_error.empty()) c.parameters["published_error"] = published_error;
  c.parameters["variants"]["default"] = options_json(v.options);
  c.thresholds = {at_most("sval_rel_diff_to_published", r.max_sval_rel_diff)};
  c.reported = {"spectral_radius"};
  c.measures["sval_rel_diff_to_published"] =
      "max relative difference of the implementation's singular values from SLICOT's published "
      "IB01AD (METH = M) ones: those of PO-MOESP's L32 block; judged only for an implementation "
      "whose singular_values_of is po-moesp (the default)";
  c.measures["fit_percent_mean"] =
      "simulation fit (%) of the implementation's model from its own x0, mean over the outputs";
  c.measures["published.fit_percent_mean"] =
      "simulation fit (%) of SLICOT's published model from its published x0";
  c.measures["fit_gain_over_published"] = "fit_percent_mean - published.fit_percent_mean";
  if (published) {
    // A model of the same order from the same data fits about as well as SLICOT's: one point of
    // fit is the margin.
    c.thresholds.push_back(at_least("fit_gain_over_published", -1.0));
    c.reported.insert(c.reported.begin(), {"fit_percent_mean", "published.fit_percent_mean"});
  } else {
    // Without the published model: at least better than the outputs' means.
    c.description += " (published model unreadable: see parameters.published_error)";
    c.thresholds.push_back(at_least("fit_percent_mean", 0));
  }
  c.run = [r, table, v, published, published_sv](const Implementation& implementation) {
    const std::vector<Experiment> data{read_record(table, r)};
    CaseOutcome outcome;
    outcome.runs.push_back(run_variant(implementation, std::nullopt, data, v, outcome.scores));
    const RunRecord& run = outcome.runs.back();
    if (run.singular_values.size() == published_sv.size())
      outcome.scores["sval_rel_diff_to_published"] =
          (run.singular_values - published_sv).cwiseQuotient(published_sv).cwiseAbs().maxCoeff();
    // Singular values of another matrix (ERA's Hankel matrix, N4SID's oblique projection) are
    // another quantity: shown, not judged against PO-MOESP's.
    if (run.end == RunEnd::kCompleted && run.singular_values_of != kPoMoespSingularValues)
      outcome.not_comparable["sval_rel_diff_to_published"] =
          implementation.name + "'s singular values are of '" + run.singular_values_of +
          "' (singular_values_of" + (run.method.empty() ? "" : ", method '" + run.method + "'") +
          "); the published ones are PO-MOESP's (IB01AD, METH = M)";
    outcome.plots["singular_values_published"] =
        std::vector<double>(published_sv.data(), published_sv.data() + published_sv.size());
    if (published) {
      const std::vector<Eigen::VectorXd> x0{published->x0};
      const double theirs = metrics::simulation_fit(published->model, data, x0).fit_percent_mean;
      outcome.scores["published.fit_percent_mean"] = theirs;
      if (outcome.scores.count("fit_percent_mean"))
        outcome.scores["fit_gain_over_published"] = outcome.scores["fit_percent_mean"] - theirs;
    }
    return outcome;
  };
  return c;
}

/// The B/D methods on the CD player (n = 8, s = 15 as in SLICOT's deck), reference only: the
/// paper's eq. (11) with its three column blocks against the joint least squares. Bounds: the
/// independent re-implementation of the full eq. (11) fits 67 %, the joint least squares 75.5 %
/// (measured here: 66.8 % and 75.5 %, tests/reference/ident/daisy_cd_player_test.cpp); 60 % for
/// eq. (11) and 70 % for the least squares leave about 6 points of margin and still reject the
/// U_f-block-only solve that `--bd eq11` once was (-38 000 %).
SuiteCase bd_methods_case(const DaisyRecord& r, const fs::path& table) {
  IdentifyOptions options = with_order(r.order);
  options.block_rows = r.block_rows;
  options.stability = StabilityMethod::kNone;
  std::vector<Variant> variants;
  for (const auto& [label, bd] :
       {std::pair{"eq11", BdMethod::kEq11}, std::pair{"ls", BdMethod::kJointLeastSquares}}) {
    Variant v{.label = label, .options = options};
    v.options.bd = bd;
    variants.push_back(v);
  }
  SuiteCase c;
  c.name = "daisy/" + r.name + "-bd";
  c.group = "daisy";
  c.description = "DaISy " + r.table + " (real data), s = " + std::to_string(r.block_rows) +
                  ", n = " + std::to_string(r.order) +
                  ": B and D by the paper's eq. (11) and by joint least squares, simulation fit";
  c.quick = r.quick;
  c.reference_only = true;
  c.parameters = {{"file", table.string()}, {"inputs", r.inputs}, {"outputs", r.outputs}};
  for (const Variant& v : variants) c.parameters["variants"][v.label] = options_json(v.options);
  c.thresholds = {at_least("eq11.fit_percent_mean", 60.0), at_least("ls.fit_percent_mean", 70.0)};
  c.reported = {"eq11.spectral_radius", "ls.spectral_radius"};
  c.run = [r, table, variants](const Implementation& implementation) {
    const std::vector<Experiment> data{read_record(table, r)};
    CaseOutcome outcome;
    for (const Variant& v : variants)
      outcome.runs.push_back(run_variant(implementation, std::nullopt, data, v, outcome.scores));
    return outcome;
  };
  return c;
}

}  // namespace

Notes add_daisy_cases(Battery& battery) {
  const std::optional<fs::path>& data = battery.data_dir;
  if (!data || !fs::exists(*data / "daisy" / "CD_player_arm.dat") ||
      !fs::exists(*data / "daisy" / "powerplant.dat"))
    return {missing_data_note("daisy/cd-player-arm, daisy/powerplant and daisy/cd-player-arm-bd",
                              "the DaISy records",
                              data,
                              "daisy")};
  const fs::path daisy = *data / "daisy";
  // CD player: the published singular values come from IB01AD's Cholesky path (ALG = C), which
  // squares cond(H) ~ 1e3: its small values carry errors ~ eps cond^2 sigma_1 / sigma_i, observed
  // up to 8e-8 against QR (tests/reference/ident/daisy_cd_player_test.cpp); 1e-6 keeps a margin
  // and still rejects a wrong scaling or block order (O(1) changes).
  // Power plant: published from ALG = Q (QR, as ours), so only rounding separates them; the
  // .dia prints 16 digits.
  const DaisyRecord records[] = {
      {"cd-player-arm", "CD_player_arm.dat", "CD_player_arm_dat", 0, 2, 2, 2, 15, 8, 1e-6, true},
      {"powerplant", "powerplant.dat", "powerplant_dat", 1, 5, 6, 3, 10, 8, 1e-9, false}};
  for (const DaisyRecord& r : records) battery.cases.push_back(daisy_case(r, daisy));
  battery.cases.push_back(bd_methods_case(records[0], daisy / records[0].table));
  return {};
}

}  // namespace locoid::suite
