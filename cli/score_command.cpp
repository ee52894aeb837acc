#include "cli/score_command.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/model_scores.hpp"
#include "reference/io/hdf5_files.hpp"
#include "suite/results/score_json.hpp"

namespace locoid::cli {
namespace {

struct ScoreOptions {
  std::string dataset, model;
};

void check_shapes(const io::DatasetFile& d, const io::ModelFile& f, const ScoreOptions& o) {
  const Eigen::Index m = d.experiments.front().u.rows(), p = d.experiments.front().y.rows();
  if (f.model.inputs() != m || f.model.outputs() != p)
    throw std::invalid_argument(
        o.model + ": the model has " + std::to_string(f.model.inputs()) + " inputs and " +
        std::to_string(f.model.outputs()) + " outputs, but " + o.dataset + " has " +
        std::to_string(m) + " and " + std::to_string(p) +
        " (hint: score a model against the dataset it was identified from)");
  if (!f.x0.empty() && f.x0.size() != d.experiments.size())
    throw std::invalid_argument(o.model + ": the model holds " + std::to_string(f.x0.size()) +
                                " initial states, but " + o.dataset + " has " +
                                std::to_string(d.experiments.size()) +
                                " experiments (hint: score a model against the dataset it was "
                                "identified from)");
  for (std::size_t j = 0; j < f.x0.size(); ++j)
    if (f.x0[j].size() != f.model.states())
      throw std::invalid_argument(o.model + ": /model/x0 entry " + std::to_string(j) + " has " +
                                  std::to_string(f.x0[j].size()) + " entries, expected " +
                                  std::to_string(f.model.states()) + " (the order)");
  if (d.truth && (d.truth->inputs() != m || d.truth->outputs() != p))
    throw std::invalid_argument(o.dataset + ": /truth does not match the experiments' m and p");
}

void run_score(const ScoreOptions& o) {
  const io::DatasetFile dataset = io::read_dataset(o.dataset);  // first: its errors come first
  const io::ModelFile model = io::read_model(o.model);
  std::cout << score_json(dataset, model, o.dataset, o.model).dump(2) << '\n';
}

}  // namespace

nlohmann::json score_json(const io::DatasetFile& dataset,
                          const io::ModelFile& model,
                          const std::string& dataset_name,
                          const std::string& model_name) {
  const ScoreOptions o{dataset_name, model_name};
  if (dataset.experiments.empty())
    throw std::invalid_argument(o.dataset + ": no experiments to score against");
  check_shapes(dataset, model, o);

  const bool has_fit = !model.x0.empty();
  std::vector<Eigen::VectorXd> x0 = model.x0;
  if (!has_fit)  // score_model needs one x0 per experiment; the fit keys are nulled below
    x0.assign(dataset.experiments.size(), Eigen::VectorXd::Zero(model.model.states()));
  const metrics::ModelScores scores = metrics::score_model(
      dataset.truth, model.model, dataset.experiments, x0, model.operating_point);

  nlohmann::json out = suite::scores_json(scores, has_fit);
  out["dataset"] = o.dataset;
  out["model"] = o.model;
  out["implementation"] = model.implementation;
  out["order"] = model.model.states();
  out["true_order"] = dataset.truth ? nlohmann::json(dataset.truth->states()) : nlohmann::json();
  out["experiments"] = dataset.experiments.size();
  return out;
}

void add_score_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("score", "Score a model file against a dataset file (JSON)");
  auto o = std::make_shared<ScoreOptions>();
  cmd->add_option("dataset", o->dataset, "the dataset file (.h5)")->required();
  cmd->add_option("model", o->model, "the model file (.h5)")->required();
  cmd->callback([o] { run_score(*o); });
}

}  // namespace locoid::cli
