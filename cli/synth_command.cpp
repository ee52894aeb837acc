#include "cli/synth_command.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "cli/option_values.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/hdf5_files.hpp"
#include "reference/io/path_json.hpp"
#include "reference/locomotion/path.hpp"
#include "synthetic/random_system.hpp"
#include "synthetic/walker.hpp"

namespace locoid::cli {
namespace {

std::string format_value(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The system's available memory (MemAvailable of /proc/meminfo), or nullopt where it cannot be
// read.
std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double kib = 0;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return std::nullopt;
}

// The generator makes one experiment at a time in memory (its input is normalized over the whole
// record and its noise level set from the whole clean output): u, the clean y and the noisy y,
// (m + 2p) doubles a sample (measured: 1.61 GB peak for one experiment of 4e6 samples, m = 3, p =
// 24). An experiment that cannot fit is refused before anything is drawn, not killed midway.
void require_experiment_fits(Eigen::Index m, Eigen::Index p, Eigen::Index samples_max) {
  const std::optional<double> available = available_memory_bytes();
  if (!available) return;
  const double needed = static_cast<double>(m + 2 * p) * static_cast<double>(samples_max) * 8.0;
  if (needed > *available)
    throw std::invalid_argument(
        "--samples: one experiment of " + std::to_string(samples_max) + " samples needs " +
        format_value(std::round(needed / 1e8) / 10) + " GB in memory (u, clean and noisy y), " +
        "more than the " + format_value(std::round(*available / 1e8) / 10) +
        " GB available (hint: split the record into more --experiments; a file of many "
        "experiments is written one experiment at a time)");
}

/// The truth and the experiments' generator of `synth lti`: experiments are drawn one at a time
/// from the same generator in the same order as simulate_experiments draws them all (N_j, x0,
/// input, noise per experiment in turn), so the data are the same whether they are kept in
/// memory or written as they come.
struct SynthLti {
  io::DatasetFile header;  ///< truth and its attributes, no experiments
  synthetic::ExperimentSpec one;
  std::mt19937_64 rng;

  io::ExperimentRecord next() {
    synthetic::SyntheticData data = synthetic::simulate_experiments(*header.truth, rng, one);
    return {std::move(data.experiments[0]), std::move(data.x0[0])};
  }
};

SynthLti synth_lti(const SynthLtiOptions& o) {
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
  require(o.gzip_level >= 0 && o.gzip_level <= 9,
          "--gzip",
          "a level 0..9 (0: no compression)",
          std::to_string(o.gzip_level));
  require_experiment_fits(o.inputs, o.outputs, samples_max);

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
      {"input", std::string(to_string(spec.input))},
      {"x0_scale", spec.x0_scale},
  };
  synthetic::ExperimentSpec one = spec;
  one.experiments = 1;
  return {std::move(file), one, rng};
}

}  // namespace

io::DatasetFile synth_lti_dataset(const SynthLtiOptions& o) {
  SynthLti generator = synth_lti(o);
  io::DatasetFile file = generator.header;
  for (Eigen::Index j = 0; j < o.experiments; ++j) {
    io::ExperimentRecord r = generator.next();
    file.experiments.push_back(std::move(r.experiment));
    file.x0.push_back(std::move(r.x0));
  }
  return file;
}

namespace {

// Only one experiment is ever in memory; the file is chunked for DatasetReader.
void run_synth_lti(const SynthLtiOptions& o) {
  SynthLti generator = synth_lti(o);
  io::write_dataset_by_experiment(
      o.output,
      generator.header,
      static_cast<std::size_t>(o.experiments),
      [&generator](std::size_t) { return generator.next(); },
      kDefaultChunkSamples,
      o.gzip_level);
}

struct SynthWalkOptions {
  std::string path;  // empty: a 5 m line, then a 90 degree left arc of radius 2 m
  double speed_m_s = 1.3, step_length_m = 0.7, fps = 60, noise_deg = 0;
  std::uint64_t seed = 1;
  int trials = 0;  // > 0: that many random trials (random_walker_params) into the -o directory
  std::string output;
};

/// The ground truth a trial was made from, for the JSON sidecar (docs/locomotion_data.md).
nlohmann::json walk_truth_json(const synthetic::WalkTrial& trial) {
  const synthetic::WalkerParams& p = trial.params;
  nlohmann::json root_path = nlohmann::json::array(), height = nlohmann::json::array(),
                 heading = nlohmann::json::array(), right = nlohmann::json::array(),
                 left = nlohmann::json::array();
  for (int f = 0; f < trial.motion.frames(); ++f) {
    const Pose pose = forward_kinematics(trial.skeleton, trial.motion, f);
    const Eigen::Vector2d ground = path_from_world(pose.world_p[0]);
    root_path.push_back({ground.x(), ground.y()});
    height.push_back(pose.world_p[0].y());
    // Path heading of the pelvis's twist: facing_rotation adds pi/2 to the heading.
    const Eigen::Quaterniond twist = heading_twist(pose.world_q[0]);
    heading.push_back((2 * std::atan2(twist.y(), twist.w()) - std::numbers::pi / 2) * 180 /
                      std::numbers::pi);
    right.push_back(trial.contact[0][static_cast<std::size_t>(f)] ? 1 : 0);
    left.push_back(trial.contact[1][static_cast<std::size_t>(f)] ? 1 : 0);
  }
  return {{"format", "locoid-walk-truth"},
          {"version", 1},
          {"generator", "locoid synth walk"},
          {"params",
           {{"speed_m_s", p.speed_m_s},
            {"step_length_m", p.step_length_m},
            {"frame_time_s", p.frame_time_s},
            {"noise_deg", p.noise_deg},
            {"seed", p.seed},
            {"path", io::path_to_json(p.path)}}},
          {"frames", trial.motion.frames()},
          {"frame_time_s", trial.motion.frame_time_s},
          {"phase_rad", std::vector<double>(trial.phase.begin(), trial.phase.end())},
          {"contact", {{"right", right}, {"left", left}}},
          {"root_path_m", root_path},
          {"root_height_m", height},
          {"root_heading_deg", heading}};
}

/// OUT.bvh -> OUT.truth.json beside it.
std::filesystem::path sidecar_path(const std::filesystem::path& bvh) {
  std::filesystem::path p = bvh;
  p.replace_extension(".truth.json");
  return p;
}

/// Writes the sidecar, then the BVH (both atomically); if the BVH fails the sidecar is removed,
/// so no half trial is left behind.
void write_trial(const synthetic::WalkTrial& trial, const std::filesystem::path& bvh) {
  const std::filesystem::path truth = sidecar_path(bvh);
  io::write_text_atomic(truth, walk_truth_json(trial).dump() + "\n");
  try {
    io::write_bvh_file(bvh, trial.skeleton, trial.motion);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(truth, ignored);
    throw;
  }
}

void run_synth_walk(const SynthWalkOptions& o) {
  require(std::isfinite(o.fps) && o.fps >= 10 && o.fps <= 1000,
          "--fps",
          "a rate in [10, 1000]",
          format_value(o.fps));
  require(o.trials >= 0, "--trials", "a non-negative integer", std::to_string(o.trials));
  if (o.trials > 0) {
    require(o.path.empty(), "--path", "no path with --trials (each trial draws its own)", o.path);
    const std::filesystem::path dir = o.output;
    std::filesystem::create_directories(dir);
    int index = 0;
    for (synthetic::WalkerParams p : synthetic::random_walker_params(o.trials, o.seed)) {
      p.frame_time_s = 1.0 / o.fps;
      char name[32];
      std::snprintf(name, sizeof name, "walk_%03d.bvh", index++);
      write_trial(synthetic::make_walk_trial(p), dir / name);
    }
    return;
  }
  synthetic::WalkerParams p;
  p.speed_m_s = o.speed_m_s;
  p.step_length_m = o.step_length_m;
  p.frame_time_s = 1.0 / o.fps;
  p.noise_deg = o.noise_deg;
  p.seed = o.seed;
  if (o.path.empty())
    p.path.segments = {LineSegment{5.0}, ArcSegment{2.0, std::numbers::pi / 2}};
  else
    p.path = io::read_path_json(o.path);
  write_trial(synthetic::make_walk_trial(p), o.output);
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
  lti->add_option("--gzip", o->gzip_level, "gzip level of u and y, 1-9 (0: not compressed)")
      ->capture_default_str();
  lti->add_option("-o,--output", o->output, "the dataset file to write (.h5)")->required();
  lti->callback([o] { run_synth_lti(*o); });
  CLI::App* walk = synth->add_subcommand(
      "walk", "Procedural walking trials on the canonical skeleton: BVH + ground-truth JSON");
  auto w = std::make_shared<SynthWalkOptions>();
  walk->add_option("--path", w->path, "path JSON file (default: a 5 m line, then a 90 deg arc)");
  walk->add_option("--speed", w->speed_m_s, "walking speed, m/s")->capture_default_str();
  walk->add_option("--step-length", w->step_length_m, "step length, m")->capture_default_str();
  walk->add_option("--fps", w->fps, "frames per second")->capture_default_str();
  walk->add_option("--noise", w->noise_deg, "smooth joint-angle noise, degrees")
      ->capture_default_str();
  walk->add_option("--seed", w->seed, "seed of the noise (and of --trials)")->capture_default_str();
  walk->add_option("--trials", w->trials, "N random trials (speed, step, path, noise) into -o DIR");
  walk->add_option("-o,--output", w->output, "OUT.bvh (and OUT.truth.json), or DIR with --trials")
      ->required();
  walk->callback([w] { run_synth_walk(*w); });
}

}  // namespace locoid::cli
