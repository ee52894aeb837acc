#include "cli/learn_command.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/mpi_launch.hpp"
#include "cli/option_values.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/tuning.hpp"

namespace locoid::cli {
namespace {

// "a,b,c,...": kSubModelCount integers >= min_value, or one that applies to all.
std::array<Eigen::Index, kSubModelCount> parse_list(const std::string& text,
                                                    const std::string& option,
                                                    Eigen::Index min_value) {
  std::vector<Eigen::Index> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    require(used == item.size() && !item.empty() && v >= min_value,
            option,
            "comma-separated integers >= " + std::to_string(min_value),
            text);
    values.push_back(static_cast<Eigen::Index>(v));
  }
  require(values.size() == kSubModelCount || values.size() == 1,
          option,
          "7 values (preprocessing, ps, s1, s2, s3, s4, s5) or one for all",
          text);
  std::array<Eigen::Index, kSubModelCount> out{};
  for (std::size_t k = 0; k < kSubModelCount; ++k) out[k] = values[values.size() == 1 ? 0 : k];
  return out;
}

}  // namespace

LocomotionModel learn_from_files(const LearnArgs& a) {
  SerialCommunicator one;
  return learn_from_files(a, one);
}

LocomotionModel learn_from_files(const LearnArgs& a, Communicator& comm) {
  LearnOptions options;
  options.orders = parse_list(a.orders, "--orders", 1);
  options.block_rows = parse_list(a.block_rows, "--block-rows", 0);
  require(std::isfinite(a.fps) && a.fps >= 0, "--fps", "a frame rate > 0", std::to_string(a.fps));
  options.frame_time_s = a.fps > 0 ? 1.0 / a.fps : 0.0;
  require(std::isfinite(a.state_memory_s) && a.state_memory_s > 0,
          "--state-memory",
          "a time > 0 s",
          std::to_string(a.state_memory_s));
  options.tuning.gait.state_memory_s = a.state_memory_s;
  apply_tuning(options.tuning, a.tune, false, "learn");
  std::vector<Capture> captures;
  for (const std::string& file : a.captures) {
    io::BvhFile f = io::read_bvh(file);
    captures.push_back({file, std::move(f.skeleton), std::move(f.motion)});
  }
  return learn_locomotion(captures, options, comm);
}

namespace {

// Learns on the ranks of comm (each reads every capture, identifies its share of the sub-models
// and receives the others'); rank 0 writes the model.
void learn_and_write(const LearnArgs& a, Communicator& comm) {
  const LocomotionModel model = learn_from_files(a, comm);
  if (!comm.root()) return;
  io::write_locomotion_model(a.out, model);
  std::cerr << "locoid: wrote " << a.out << " (" << a.captures.size() << " captures, "
            << 1.0 / model.frame_time_s << " fps, unit " << model.unit << ", step "
            << std::setprecision(3) << model.step_frequency_hz << " Hz, cutoff " << model.cutoff_hz
            << " Hz, mean speed " << model.mean_speed_m_s << " m/s)\n";
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    const SubModel& s = model.models[k];
    const char* name = to_string(static_cast<SubModelId>(k));
    std::cerr << "  " << name << ": n " << s.model.states() << ", s " << s.block_rows << ", m "
              << s.model.inputs() << ", p " << s.model.outputs() << ", rho "
              << spectral_radius(s.model.A) << ", " << s.status << "\n";
    if (s.status != "success")
      std::cerr << "locoid: warning: " << name << ": " << s.message << "\n";
  }
}

}  // namespace

void add_learn_command(CLI::App& app) {
  auto args = std::make_shared<LearnArgs>();
  CLI::App* cmd = app.add_subcommand(
      "learn", "Learn the locomotion model (preprocessing, PS, S1..S5) from BVH captures");
  cmd->add_option("BVH", args->captures, "training captures (one skeleton)")->required();
  cmd->add_option("-o,--output", args->out, "locomotion model file (HDF5, written atomically)")
      ->required();
  cmd->add_option("--orders",
                  args->orders,
                  "orders of preprocessing, ps, s1, s2, s3, s4, s5 (default the paper's)");
  cmd->add_option("--block-rows",
                  args->block_rows,
                  "block rows per sub-model (7 values or one; 0 = identify's default)");
  cmd->add_option("--fps",
                  args->fps,
                  "the models' frame rate: every capture is resampled to it first (default 30; 0 "
                  "keeps the captures' own, which must then agree)");
  cmd->add_option("--state-memory",
                  args->state_memory_s,
                  "PS and S1..S5 get rho(A) <= exp(-frame time / this) (seconds)");
  cmd->add_option("--tune",
                  args->tune,
                  "NAME=VALUE: set a tuning value, recorded in the model, e.g. "
                  "turn.min_explained=0.4 (docs/locomotion.md, \"Tuning\"; repeatable)");
  cmd->callback(
      [args] { run_on_ranks("learn", [&](Communicator& comm) { learn_and_write(*args, comm); }); });
}

}  // namespace locoid::cli
