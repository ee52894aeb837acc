#include "cli/identify_command.hpp"

#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/option_values.hpp"

namespace locoid::cli {
namespace {

struct IdentifyCommandOptions {
  std::string dataset, output;
  std::string order = "auto", block_rows = "auto";
  std::string order_rule = "noise-floor", bd = "ls", x0 = "ls", rfactor = "auto";
  std::string stability = "auto";
  double stability_margin = 1e-3;
  int threads = 1;
  bool no_feedthrough = false, remove_mean = false;
};

IdentifyOptions to_identify_options(const IdentifyCommandOptions& o) {
  IdentifyOptions options;
  options.order = parse_order(o.order, "--order");
  options.block_rows = parse_block_rows(o.block_rows, "--block-rows");
  if (options.order > 0 && options.block_rows > 0 && options.order >= options.block_rows)
    throw std::invalid_argument(
        "--order " + std::to_string(options.order) + " must be smaller than --block-rows " +
        std::to_string(options.block_rows) + " (hint: raise --block-rows or leave it auto)");
  options.order_rule = parse_order_rule(o.order_rule);
  options.bd = parse_bd_method(o.bd);
  options.x0 = parse_x0_method(o.x0);
  options.rfactor = parse_rfactor(o.rfactor);
  options.stability = parse_stability(o.stability);
  if (!(o.stability_margin >= 0 && o.stability_margin < 1))
    throw std::invalid_argument("--stability-margin: expected a number in [0, 1), got " +
                                std::to_string(o.stability_margin));
  options.stability_margin = o.stability_margin;
  if (o.threads < 1 || o.threads > 256)
    throw std::invalid_argument("--threads: expected an integer in [1, 256], got " +
                                std::to_string(o.threads) + " (hint: one per core)");
  options.threads = o.threads;
  options.feedthrough = !o.no_feedthrough;
  options.remove_operating_point = o.remove_mean;
  return options;
}

void run_identify(const IdentifyCommandOptions& o) {
  const IdentifyOptions options = to_identify_options(o);  // validate before reading anything
  const io::DatasetFile dataset = io::read_dataset(o.dataset);
  const auto start = std::chrono::steady_clock::now();
  const IdentifyResult result = identify(dataset.experiments, options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::ModelFile model = make_model_file(result, options, wall);
  io::write_model(o.output, model);
  if (result.status != IdentifyStatus::kSuccess)
    std::cerr << "locoid: warning: " << o.output << " written with status "
              << to_string(result.status) << ": " << result.message << '\n';
}

}  // namespace

io::ModelFile make_model_file(const IdentifyResult& result,
                              const IdentifyOptions& options,
                              double wall_seconds) {
  const StateSpaceModel& m = result.model;
  if (!m.A.allFinite() || !m.B.allFinite() || !m.C.allFinite() || !m.D.allFinite())
    throw std::runtime_error("identification produced a model with NaN or Inf (status " +
                             std::string(to_string(result.status)) + ": " + result.message +
                             "); no model written");
  for (const auto& x0 : result.x0)
    if (!x0.allFinite())
      throw std::runtime_error(
          "identification produced an initial state with NaN or Inf; "
          "no model written");

  io::ModelFile file;
  file.model = m;
  file.x0 = result.x0;
  file.singular_values = result.singular_values;
  file.implementation = "reference";
  file.seconds = wall_seconds;
  file.operating_point = result.operating_point;
  const StageTimes& t = result.seconds;
  file.attributes = {
      {"order", static_cast<std::int64_t>(result.order)},
      {"block_rows", static_cast<std::int64_t>(result.block_rows)},
      {"status", std::string(to_string(result.status))},
      {"message", result.message},
      {"condition_ac", result.condition.ac},
      {"condition_bd", result.condition.bd},
      {"condition_x0", result.condition.x0},
      {"seconds_hankel", t.hankel},
      {"seconds_rfactor", t.rfactor},
      {"seconds_svd", t.svd},
      {"seconds_ac", t.ac},
      {"seconds_bd", t.bd},
      {"seconds_x0", t.x0},
      {"seconds_stability", t.stability},
      {"seconds_total", t.total},
      {"rfactor", std::string(to_string(result.rfactor_used))},
      {"rfactor_requested", std::string(to_string(options.rfactor))},
      {"rfactor_note", result.rfactor_note},
      {"stability", std::string(to_string(result.stability.method))},
      {"stability_requested", std::string(to_string(options.stability))},
      {"stability_margin", options.stability_margin},
      {"threads", static_cast<std::int64_t>(options.threads)},
      {"stability_changed", static_cast<std::int64_t>(result.stability.changed ? 1 : 0)},
      {"stability_success", static_cast<std::int64_t>(result.stability.success ? 1 : 0)},
      {"stability_solver", result.stability.solver},
      {"stability_message", result.stability.message},
      {"rho_before", result.stability.rho_before},
      {"rho_after", result.stability.rho_after},
      {"stability_solver_status", result.stability.solver_status},
      {"stability_solver_code", static_cast<std::int64_t>(result.stability.solver_code)},
      {"stability_iterations", static_cast<std::int64_t>(result.stability.iterations)},
      {"stability_cuts", static_cast<std::int64_t>(result.stability.cuts)},
      {"stability_already_stable",
       static_cast<std::int64_t>(result.stability.already_stable ? 1 : 0)},
      {"residual_before", result.stability.residual_before},
      {"residual_after", result.stability.residual_after},
      {"residual_increase", result.stability.residual_increase},
      {"fit_before", result.stability.fit_before},
      {"fit_after", result.stability.fit_after},
      {"fit_increase", result.stability.fit_increase},
      {"order_rule", std::string(to_string(options.order_rule))},
      {"order_requested", static_cast<std::int64_t>(options.order)},
      {"block_rows_requested", static_cast<std::int64_t>(options.block_rows)},
      {"bd_method", std::string(to_string(options.bd))},
      {"x0_method", std::string(to_string(options.x0))},
      {"feedthrough", static_cast<std::int64_t>(options.feedthrough ? 1 : 0)},
      {"remove_mean", static_cast<std::int64_t>(options.remove_operating_point ? 1 : 0)},
  };
  return file;
}

void add_identify_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("identify", "Identify one LTI model from a dataset file");
  auto o = std::make_shared<IdentifyCommandOptions>();
  cmd->add_option("dataset", o->dataset, "the dataset file (.h5)")->required();
  cmd->add_option("-o,--output", o->output, "the model file to write (.h5)")->required();
  cmd->add_option("--order", o->order, "n, a positive integer, or auto")->capture_default_str();
  cmd->add_option("--block-rows", o->block_rows, "s, a positive integer > n, or auto")
      ->capture_default_str();
  cmd->add_option("--order-rule", o->order_rule, "noise-floor|largest-gap|validation (with --order auto)")
      ->capture_default_str();
  cmd->add_flag("--no-feedthrough", o->no_feedthrough, "fix D = 0");
  cmd->add_option("--bd", o->bd, "B/D estimate: ls (joint least squares) or eq11")
      ->capture_default_str();
  cmd->add_option("--x0", o->x0, "x0 estimate: ls (whole record) or eq16 (first s samples)")
      ->capture_default_str();
  cmd->add_flag("--remove-mean", o->remove_mean, "subtract per-channel means first");
  cmd->add_option("--rfactor", o->rfactor, "R factor strategy: qr, stream, gram or auto")
      ->capture_default_str();
  cmd->add_option("--stability", o->stability, "stability enforcement: auto, none, lmi, cg, pad")
      ->capture_default_str();
  cmd->add_option(
         "--stability-margin", o->stability_margin, "enforced models get rho(A) <= 1 - margin")
      ->capture_default_str();
  cmd->add_option("--threads",
                  o->threads,
                  "worker threads for the R factor and the B/D Gram matrices (BLAS threads: "
                  "OPENBLAS_NUM_THREADS)")
      ->capture_default_str();
  cmd->callback([o] { run_identify(*o); });
}

}  // namespace locoid::cli
