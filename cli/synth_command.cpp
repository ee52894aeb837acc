#include "cli/synth_command.hpp"

#include <memory>
#include <string>

#include "app/option_values.hpp"
#include "app/synth.hpp"

namespace locoid::cli {
namespace {

/// `synth lti`'s flags: the request's fields, and the two that are spelled otherwise.
struct SynthLtiFlags {
  app::SynthLtiRequest request;
  bool no_feedthrough = false;
  std::string input = "white";
};

void run_synth_lti(const SynthLtiFlags& f) {
  app::SynthLtiRequest request = f.request;
  request.system.feedthrough = !f.no_feedthrough;
  request.experiments.input = app::parse_input_kind(f.input);
  app::run_synth_lti(request);
}

void add_lti(CLI::App& synth) {
  CLI::App* lti = synth.add_subcommand("lti", "A random stable LTI system and its experiments");
  auto f = std::make_shared<SynthLtiFlags>();
  app::SynthLtiRequest& r = f->request;
  lti->add_option("--states", r.system.n, "n, the number of states")->capture_default_str();
  lti->add_option("--inputs", r.system.m, "m, the number of inputs")->capture_default_str();
  lti->add_option("--outputs", r.system.p, "p, the number of outputs")->capture_default_str();
  lti->add_option("--experiments", r.experiments.experiments, "K, the number of experiments")
      ->capture_default_str();
  lti->add_option("--samples",
                  r.experiments.samples_min,
                  "N_j, samples per experiment (the minimum with --samples-max)")
      ->required();
  lti->add_option("--samples-max",
                  r.experiments.samples_max,
                  "N_j is drawn uniformly in [samples, samples-max]");
  lti->add_option("--pole-radius", r.system.max_pole_radius, "largest pole modulus")
      ->capture_default_str();
  lti->add_option("--min-pole-radius", r.system.min_pole_radius, "smallest pole modulus")
      ->capture_default_str();
  lti->add_option(
      "--snr", r.experiments.snr_db, "per-channel output SNR in dB (default: no noise)");
  lti->add_flag("--no-feedthrough", f->no_feedthrough, "D = 0");
  lti->add_option("--seed", r.seed, "seed of the std::mt19937_64 generator")->capture_default_str();
  lti->add_option("--input", f->input, "white|prbs|multisine|lowpass")->capture_default_str();
  lti->add_option("--gzip", r.gzip_level, "gzip level of u and y, 1-9 (0: not compressed)")
      ->capture_default_str();
  lti->add_option("-o,--output", r.output, "the dataset file to write (.h5)")->required();
  lti->callback([f] { run_synth_lti(*f); });
}

void add_walk(CLI::App& synth) {
  CLI::App* walk = synth.add_subcommand(
      "walk", "Procedural walking trials on the canonical skeleton: BVH + ground-truth JSON");
  auto r = std::make_shared<app::SynthWalkRequest>();
  synthetic::WalkerParams& w = r->walker;
  walk->add_option(
      "--path", r->path_file, "path JSON file (default: a 5 m line, then a 90 deg arc)");
  walk->add_option("--speed", w.speed_m_s, "walking speed, m/s")->capture_default_str();
  walk->add_option("--step-length", w.step_length_m, "step length, m")->capture_default_str();
  walk->add_option("--fps", r->fps, "frames per second")->capture_default_str();
  walk->add_option("--noise", w.noise_deg, "smooth joint-angle noise, degrees")
      ->capture_default_str();
  walk->add_option("--seed", w.seed, "seed of the noise (and of --trials)")->capture_default_str();
  walk->add_option("--trials", r->trials, "N random trials (speed, step, path, noise) into -o DIR");
  walk->add_option("-o,--output", r->output, "OUT.bvh (and OUT.truth.json), or DIR with --trials")
      ->required();
  walk->callback([r] { app::run_synth_walk(*r); });
}

}  // namespace

void add_synth_command(CLI::App& app) {
  CLI::App* synth = app.add_subcommand("synth", "Generate ground-truth datasets");
  synth->require_subcommand(1);
  add_lti(*synth);
  add_walk(*synth);
}

}  // namespace locoid::cli
