#include "app/score.hpp"

#include <stdexcept>
#include <vector>

#include "app/option_values.hpp"
#include "reference/ident/experiment_checks.hpp"
#include "reference/io/dataset_reader.hpp"
#include "suite/results/score_json.hpp"

namespace locoid::app {
namespace {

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

ScoreResult score(const SampleSource& dataset,
                  const std::optional<StateSpaceModel>& truth,
                  const io::ModelFile& model,
                  const std::string& dataset_name,
                  const std::string& model_name,
                  Eigen::Index chunk_samples) {
  if (dataset.experiments() == 0)
    throw std::invalid_argument(dataset_name + ": no experiments to score against");
  check_shapes(dataset, truth, model, dataset_name, model_name);
  ScoreResult out;
  out.has_fit = !model.x0.empty();
  std::vector<Eigen::VectorXd> x0 = model.x0;
  if (!out.has_fit)  // score_model needs one x0 per experiment; the fit is not reported
    x0.assign(dataset.experiments(), Eigen::VectorXd::Zero(model.model.states()));
  out.scores =
      metrics::score_model(truth, model.model, dataset, x0, model.operating_point, chunk_samples);
  out.dataset = dataset_name;
  out.model = model_name;
  out.implementation = model.implementation;
  out.order = model.model.states();
  if (truth) out.truth_order = truth->states();
  out.experiments = dataset.experiments();
  return out;
}

}  // namespace

nlohmann::json ScoreResult::to_json() const {
  nlohmann::json out = suite::scores_json(scores, has_fit);
  out["dataset"] = dataset;
  out["model"] = model;
  out["implementation"] = implementation;
  out["order"] = order;
  out["true_order"] = truth_order ? nlohmann::json(*truth_order) : nlohmann::json();
  out["experiments"] = experiments;
  return out;
}

ScoreResult run_score(const ScoreRequest& request) {
  check_chunk_samples(request.chunk_samples);
  const auto model_of = [&]() -> io::ModelFile {
    if (const auto* file = std::get_if<std::string>(&request.model)) return io::read_model(*file);
    return std::get<io::ModelFile>(request.model);
  };
  const std::string model_name = std::holds_alternative<std::string>(request.model)
                                     ? std::get<std::string>(request.model)
                                     : request.model_name;
  if (const auto* file = std::get_if<std::string>(&request.dataset)) {
    // Read chunk by chunk (io::DatasetReader): memory does not grow with the dataset's length.
    const io::DatasetReader dataset(*file);  // first: its errors come first
    const std::optional<StateSpaceModel> truth =
        io::read_truth(*file, dataset.inputs(), dataset.outputs());
    return score(dataset, truth, model_of(), *file, model_name, request.chunk_samples);
  }
  const io::DatasetFile& dataset = std::get<io::DatasetFile>(request.dataset);
  const std::string& name = request.dataset_name;
  if (dataset.experiments.empty())  // a MemorySource needs at least one experiment
    throw std::invalid_argument(name + ": no experiments to score against");
  check_experiments(dataset.experiments, name, EmptyInputs::kZeroByNOrEmpty);
  return score(MemorySource(dataset.experiments),
               dataset.truth,
               model_of(),
               name,
               model_name,
               request.chunk_samples);
}

}  // namespace locoid::app
