#include "cli/score_command.hpp"

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/option_values.hpp"
#include "metrics/model_scores.hpp"
#include "reference/ident/experiment_checks.hpp"
#include "reference/io/dataset_reader.hpp"
#include "suite/results/score_json.hpp"

namespace locoid::cli {
namespace {

struct ScoreOptions {
  std::string dataset, model;
  Eigen::Index chunk_samples = kDefaultChunkSamples;
};

void check_shapes(const SampleSource& d,
                  const std::optional<StateSpaceModel>& truth,
                  const io::ModelFile& f,
                  const std::string& dataset_name,
                  const std::string& model_name) {
  const Eigen::Index m = d.inputs(), p = d.outputs();
  if (f.model.inputs() != m || f.model.outputs() != p)
    throw std::invalid_argument(
        model_name + ": the model has " + std::to_string(f.model.inputs()) + " inputs and " +
        std::to_string(f.model.outputs()) + " outputs, but " + dataset_name + " has " +
        std::to_string(m) + " and " + std::to_string(p) +
        " (hint: score a model against the dataset it was identified from)");
  if (!f.x0.empty() && f.x0.size() != d.experiments())
    throw std::invalid_argument(model_name + ": the model holds " + std::to_string(f.x0.size()) +
                                " initial states, but " + dataset_name + " has " +
                                std::to_string(d.experiments()) +
                                " experiments (hint: score a model against the dataset it was "
                                "identified from)");
  for (std::size_t j = 0; j < f.x0.size(); ++j)
    if (f.x0[j].size() != f.model.states())
      throw std::invalid_argument(model_name + ": /model/x0 entry " + std::to_string(j) + " has " +
                                  std::to_string(f.x0[j].size()) + " entries, expected " +
                                  std::to_string(f.model.states()) + " (the order)");
  if (truth && (truth->inputs() != m || truth->outputs() != p))
    throw std::invalid_argument(dataset_name + ": /truth has " + std::to_string(truth->inputs()) +
                                " inputs and " + std::to_string(truth->outputs()) +
                                " outputs, expected the experiments' " + std::to_string(m) +
                                " and " + std::to_string(p) +
                                " (hint: the truth is the system that made the data)");
}

// The dataset is read chunk by chunk (io::DatasetReader): memory does not grow with its length.
void run_score(const ScoreOptions& o) {
  check_chunk_samples(o.chunk_samples);
  const io::DatasetReader dataset(o.dataset);  // first: its errors come first
  const std::optional<StateSpaceModel> truth =
      io::read_truth(o.dataset, dataset.inputs(), dataset.outputs());
  const io::ModelFile model = io::read_model(o.model);
  std::cout << score_json(dataset, truth, model, o.dataset, o.model, o.chunk_samples).dump(2)
            << '\n';
}

}  // namespace

nlohmann::json score_json(const SampleSource& dataset,
                          const std::optional<StateSpaceModel>& truth,
                          const io::ModelFile& model,
                          const std::string& dataset_name,
                          const std::string& model_name,
                          Eigen::Index chunk_samples) {
  if (dataset.experiments() == 0)
    throw std::invalid_argument(dataset_name + ": no experiments to score against");
  check_shapes(dataset, truth, model, dataset_name, model_name);

  const bool has_fit = !model.x0.empty();
  std::vector<Eigen::VectorXd> x0 = model.x0;
  if (!has_fit)  // score_model needs one x0 per experiment; the fit keys are nulled below
    x0.assign(dataset.experiments(), Eigen::VectorXd::Zero(model.model.states()));
  const metrics::ModelScores scores =
      metrics::score_model(truth, model.model, dataset, x0, model.operating_point, chunk_samples);

  nlohmann::json out = suite::scores_json(scores, has_fit);
  out["dataset"] = dataset_name;
  out["model"] = model_name;
  out["implementation"] = model.implementation;
  out["order"] = model.model.states();
  out["true_order"] = truth ? nlohmann::json(truth->states()) : nlohmann::json();
  out["experiments"] = dataset.experiments();
  return out;
}

nlohmann::json score_json(const io::DatasetFile& dataset,
                          const io::ModelFile& model,
                          const std::string& dataset_name,
                          const std::string& model_name) {
  if (dataset.experiments.empty())  // a MemorySource needs at least one experiment
    throw std::invalid_argument(dataset_name + ": no experiments to score against");
  check_experiments(dataset.experiments, dataset_name, EmptyInputs::kZeroByNOrEmpty);
  return score_json(
      MemorySource(dataset.experiments), dataset.truth, model, dataset_name, model_name);
}

void add_score_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("score", "Score a model file against a dataset file (JSON)");
  auto o = std::make_shared<ScoreOptions>();
  cmd->add_option("dataset", o->dataset, "the dataset file (.h5)")->required();
  cmd->add_option("model", o->model, "the model file (.h5)")->required();
  cmd->add_option("--chunk-samples",
                  o->chunk_samples,
                  "samples read and held at a time (memory independent of the dataset's length)")
      ->capture_default_str();
  cmd->callback([o] { run_score(*o); });
}

}  // namespace locoid::cli
