#include "cli/score_command.hpp"

#include <iostream>
#include <memory>
#include <string>

#include "app/score.hpp"

namespace locoid::cli {
namespace {

struct ScoreFlags {
  std::string dataset, model;
  Eigen::Index chunk_samples = kDefaultChunkSamples;
};

void run_score(const ScoreFlags& f) {
  const app::ScoreResult result =
      app::run_score({.dataset = f.dataset, .model = f.model, .chunk_samples = f.chunk_samples});
  std::cout << result.to_json().dump(2) << '\n';
}

}  // namespace

void add_score_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("score", "Score a model file against a dataset file (JSON)");
  auto o = std::make_shared<ScoreFlags>();
  cmd->add_option("dataset", o->dataset, "the dataset file (.h5)")->required();
  cmd->add_option("model", o->model, "the model file (.h5)")->required();
  cmd->add_option("--chunk-samples",
                  o->chunk_samples,
                  "samples read and held at a time (memory independent of the dataset's length)")
      ->capture_default_str();
  cmd->callback([o] { run_score(*o); });
}

}  // namespace locoid::cli
