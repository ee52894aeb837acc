#include "app/synth.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "app/option_values.hpp"
#include "reference/ident/sample_source.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/path_json.hpp"
#include "reference/locomotion/path.hpp"

namespace locoid::app {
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

SynthLti synth_lti(const SynthLtiRequest& o) {
  const synthetic::SystemSpec& system = o.system;
  synthetic::ExperimentSpec spec = o.experiments;
  require(system.n >= 1, "--states", "a positive integer", std::to_string(system.n));
  require(system.m >= 0, "--inputs", "a non-negative integer", std::to_string(system.m));
  require(system.p >= 1, "--outputs", "a positive integer", std::to_string(system.p));
  require(spec.experiments >= 1,
          "--experiments",
          "a positive integer",
          std::to_string(spec.experiments));
  require(
      spec.samples_min >= 1, "--samples", "a positive integer", std::to_string(spec.samples_min));
  if (spec.samples_max == 0) spec.samples_max = spec.samples_min;
  require(spec.samples_max >= spec.samples_min,
          "--samples-max",
          "at least --samples (" + std::to_string(spec.samples_min) + ")",
          std::to_string(spec.samples_max));
  require(std::isfinite(system.max_pole_radius) && system.max_pole_radius > 0,
          "--pole-radius",
          "a positive number",
          format_value(system.max_pole_radius));
  require(system.min_pole_radius > 0 && system.min_pole_radius <= system.max_pole_radius,
          "--min-pole-radius",
          "a positive number no larger than --pole-radius",
          format_value(system.min_pole_radius));
  require(!std::isnan(spec.snr_db), "--snr", "a number in dB (or inf)", "nan");
  require(o.gzip_level >= 0 && o.gzip_level <= 9,
          "--gzip",
          "a level 0..9 (0: no compression)",
          std::to_string(o.gzip_level));
  require_experiment_fits(system.m, system.p, spec.samples_max);

  std::mt19937_64 rng(o.seed);
  io::DatasetFile file;
  file.truth = synthetic::random_system(rng, system);
  file.truth_attributes = {
      {"generator", std::string("locoid synth lti")},
      {"seed", static_cast<std::int64_t>(o.seed)},
      {"states", static_cast<std::int64_t>(system.n)},
      {"inputs", static_cast<std::int64_t>(system.m)},
      {"outputs", static_cast<std::int64_t>(system.p)},
      {"experiments", static_cast<std::int64_t>(spec.experiments)},
      {"samples_min", static_cast<std::int64_t>(spec.samples_min)},
      {"samples_max", static_cast<std::int64_t>(spec.samples_max)},
      {"pole_radius", system.max_pole_radius},
      {"min_pole_radius", system.min_pole_radius},
      {"snr_db", spec.snr_db},
      {"feedthrough", static_cast<std::int64_t>(system.feedthrough ? 1 : 0)},
      {"input", std::string(to_string(spec.input))},
      {"x0_scale", spec.x0_scale},
  };
  synthetic::ExperimentSpec one = spec;
  one.experiments = 1;
  return {std::move(file), one, rng};
}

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

}  // namespace

SynthLtiResult run_synth_lti(const SynthLtiRequest& request) {
  SynthLti generator = synth_lti(request);
  const auto experiments = static_cast<std::size_t>(request.experiments.experiments);
  SynthLtiResult out{generator.header};
  if (request.output.empty()) {
    for (std::size_t j = 0; j < experiments; ++j) {
      io::ExperimentRecord r = generator.next();
      out.dataset.experiments.push_back(std::move(r.experiment));
      out.dataset.x0.push_back(std::move(r.x0));
    }
    return out;
  }
  // Only one experiment is ever in memory; the file is chunked for DatasetReader.
  io::write_dataset_by_experiment(
      request.output,
      generator.header,
      experiments,
      [&generator](std::size_t) { return generator.next(); },
      kDefaultChunkSamples,
      request.gzip_level);
  return out;
}

SynthWalkResult run_synth_walk(const SynthWalkRequest& o) {
  require(std::isfinite(o.fps) && o.fps >= 10 && o.fps <= 1000,
          "--fps",
          "a rate in [10, 1000]",
          format_value(o.fps));
  require(o.trials >= 0, "--trials", "a non-negative integer", std::to_string(o.trials));
  SynthWalkResult out;
  if (o.trials > 0) {
    require(o.path_file.empty(),
            "--path",
            "no path with --trials (each trial draws its own)",
            o.path_file);
    const std::filesystem::path dir = o.output;
    std::filesystem::create_directories(dir);
    int index = 0;
    for (synthetic::WalkerParams p : synthetic::random_walker_params(o.trials, o.walker.seed)) {
      p.frame_time_s = 1.0 / o.fps;
      char name[32];
      std::snprintf(name, sizeof name, "walk_%03d.bvh", index++);
      out.written.push_back(dir / name);
      write_trial(synthetic::make_walk_trial(p), out.written.back());
    }
    return out;
  }
  synthetic::WalkerParams p = o.walker;
  p.frame_time_s = 1.0 / o.fps;
  if (!o.path_file.empty())
    p.path = io::read_path_json(o.path_file);
  else if (p.path.segments.empty())
    p.path.segments = {LineSegment{5.0}, ArcSegment{2.0, std::numbers::pi / 2}};
  write_trial(synthetic::make_walk_trial(p), o.output);
  out.written.push_back(o.output);
  return out;
}

}  // namespace locoid::app
