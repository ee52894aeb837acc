#include "cli/synth_command.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "cli/option_values.hpp"
#include "reference/io/hdf5_files.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::cli {
namespace {

struct SynthLtiOptions {
  Eigen::Index states = 4, inputs = 2, outputs = 3, experiments = 3;
  Eigen::Index samples = 400, samples_max = 0;  // 0: same as samples
  double pole_radius = 0.95, min_pole_radius = 0.3;
  double snr_db = std::numeric_limits<double>::infinity();
  bool no_feedthrough = false;
  std::uint64_t seed = 1;
  std::string input = "white";
  std::string output;
};

std::string format_value(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void run_synth_lti(const SynthLtiOptions& o) {
  require(o.states >= 1, "--states", "a positive integer", std::to_string(o.states));
  require(o.inputs >= 0, "--inputs", "a non-negative integer", std::to_string(o.inputs));
  require(o.outputs >= 1, "--outputs", "a positive integer", std::to_string(o.outputs));
  require(o.experiments >= 1, "--experiments", "a positive integer", std::to_string(o.experiments));
  require(o.samples >= 1, "--samples", "a positive integer", std::to_string(o.samples));
  const Eigen::Index samples_max = o.samples_max == 0 ? o.samples : o.samples_max;
  require(samples_max >= o.samples,
          "--samples-max",
          "at least --samples (" + std::to_string(o.samples) + ")",
          std::to_string(samples_max));
  require(std::isfinite(o.pole_radius) && o.pole_radius > 0,
          "--pole-radius",
          "a positive number",
          format_value(o.pole_radius));
  require(o.min_pole_radius > 0 && o.min_pole_radius <= o.pole_radius,
          "--min-pole-radius",
          "a positive number no larger than --pole-radius",
          format_value(o.min_pole_radius));
  require(!std::isnan(o.snr_db), "--snr", "a number in dB (or inf)", "nan");

  synthetic::SystemSpec system;
  system.n = o.states;
  system.m = o.inputs;
  system.p = o.outputs;
  system.max_pole_radius = o.pole_radius;
  system.min_pole_radius = o.min_pole_radius;
  system.feedthrough = !o.no_feedthrough;
  synthetic::ExperimentSpec spec;
  spec.experiments = o.experiments;
  spec.samples_min = o.samples;
  spec.samples_max = samples_max;
  spec.input = parse_input_kind(o.input);
  spec.snr_db = o.snr_db;

  std::mt19937_64 rng(o.seed);
  io::DatasetFile file;
  file.truth = synthetic::random_system(rng, system);
  synthetic::SyntheticData data = synthetic::simulate_experiments(*file.truth, rng, spec);
  file.experiments = std::move(data.experiments);
  for (auto& x0 : data.x0) file.x0.emplace_back(std::move(x0));
  file.truth_attributes = {
      {"generator", std::string("locoid synth lti")},
      {"seed", static_cast<std::int64_t>(o.seed)},
      {"states", static_cast<std::int64_t>(o.states)},
      {"inputs", static_cast<std::int64_t>(o.inputs)},
      {"outputs", static_cast<std::int64_t>(o.outputs)},
      {"experiments", static_cast<std::int64_t>(o.experiments)},
      {"samples_min", static_cast<std::int64_t>(o.samples)},
      {"samples_max", static_cast<std::int64_t>(samples_max)},
      {"pole_radius", o.pole_radius},
      {"min_pole_radius", o.min_pole_radius},
      {"snr_db", o.snr_db},
      {"feedthrough", static_cast<std::int64_t>(system.feedthrough ? 1 : 0)},
      {"input", std::string(option_name(spec.input))},
      {"x0_scale", spec.x0_scale},
  };
  io::write_dataset(o.output, file);
}

}  // namespace

void add_synth_command(CLI::App& app) {
  CLI::App* synth = app.add_subcommand("synth", "Generate ground-truth datasets");
  synth->require_subcommand(1);
  CLI::App* lti = synth->add_subcommand("lti", "A random stable LTI system and its experiments");
  auto o = std::make_shared<SynthLtiOptions>();
  lti->add_option("--states", o->states, "n, the number of states")->capture_default_str();
  lti->add_option("--inputs", o->inputs, "m, the number of inputs")->capture_default_str();
  lti->add_option("--outputs", o->outputs, "p, the number of outputs")->capture_default_str();
  lti->add_option("--experiments", o->experiments, "K, the number of experiments")
      ->capture_default_str();
  lti->add_option(
         "--samples", o->samples, "N_j, samples per experiment (the minimum with --samples-max)")
      ->required();
  lti->add_option(
      "--samples-max", o->samples_max, "N_j is drawn uniformly in [samples, samples-max]");
  lti->add_option("--pole-radius", o->pole_radius, "largest pole modulus")->capture_default_str();
  lti->add_option("--min-pole-radius", o->min_pole_radius, "smallest pole modulus")
      ->capture_default_str();
  lti->add_option("--snr", o->snr_db, "per-channel output SNR in dB (default: no noise)");
  lti->add_flag("--no-feedthrough", o->no_feedthrough, "D = 0");
  lti->add_option("--seed", o->seed, "seed of the std::mt19937_64 generator")
      ->capture_default_str();
  lti->add_option("--input", o->input, "white|prbs|multisine|lowpass")->capture_default_str();
  lti->add_option("-o,--output", o->output, "the dataset file to write (.h5)")->required();
  lti->callback([o] { run_synth_lti(*o); });
}

}  // namespace locoid::cli
