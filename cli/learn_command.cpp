#include "cli/learn_command.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/learn.hpp"
#include "app/option_values.hpp"
#include "cli/mpi_launch.hpp"
#include "cli/progress.hpp"
#include "reference/locomotion/walking_part.hpp"

namespace locoid::cli {
namespace {

/// The flags as given (the per-sub-model lists and the rate as the user spells them).
struct LearnFlags {
  app::LearnRequest request;
  std::string orders = "10,10,15,15,10,10,10";
  std::string block_rows = "0";
  double fps = 30;  // 1 / kModelFrameTimeS; 0 keeps the captures' own rate
};

app::LearnRequest to_request(const LearnFlags& f) {
  app::LearnRequest r = f.request;
  r.options.orders = app::parse_sub_model_values(f.orders, "--orders", 1);
  r.options.block_rows = app::parse_sub_model_values(f.block_rows, "--block-rows", 0);
  r.options.frame_time_s = app::frame_time_of_rate(f.fps, "--fps");
  return r;
}

void print_summary(const app::LearnRequest& r, const LocomotionModel& model) {
  std::cerr << "locoid: wrote " << r.output << " (" << r.captures.size() << " captures, "
            << 1.0 / model.frame_time_s << " fps, unit " << model.unit << ", step "
            << std::setprecision(3) << model.step_frequency_hz << " Hz, cutoff " << model.cutoff_hz
            << " Hz, mean speed " << model.mean_speed_m_s << " m/s)\n";
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    const SubModel& s = model.models[k];
    const char* name = to_string(static_cast<SubModelId>(k));
    std::cerr << "  " << name << ": n " << s.model.states() << ", s " << s.block_rows << ", m "
              << s.model.inputs() << ", p " << s.model.outputs();
    if (s.principal_outputs > 0) std::cerr << " (" << s.principal_outputs << " principal)";
    std::cerr << ", rho " << spectral_radius(s.model.A) << ", " << s.status << "\n";
    if (s.status != "success")
      std::cerr << "locoid: warning: " << name << ": " << s.message << "\n";
  }
  // A capture that stands, turns round or does other things besides walking (walking_part.hpp):
  // one line with its parts, which are consecutive trials of one name.
  const double dt = model.frame_time_s;
  for (std::size_t j = 0; j < model.trials.size();) {
    const TrainingTrial& first = model.trials[j];
    std::ostringstream parts;
    parts << std::fixed << std::setprecision(2);
    std::size_t k = j;
    Eigen::Index frames = 0;
    for (; k < model.trials.size() && model.trials[k].name == first.name; ++k) {
      const TrainingTrial& t = model.trials[k];
      parts << (k > j ? ", " : "") << part_seconds(t, dt);
      frames += t.frames();
    }
    if (frames < first.capture_frames)
      std::cerr << "locoid: note: learn: " << first.name << ": learned from its walking part"
                << (k - j > 1 ? "s, " : ", ") << parts.str() << " s of " << std::fixed
                << std::setprecision(2) << first.capture_frames * dt
                << " s (docs/locomotion.md, \"The walking part\")\n"
                << std::defaultfloat;
    j = k;
  }
}

// On a terminal, rank 0 shows the captures read, then the sub-models identified (every rank
// holds all of them after each step of the cascade).
app::LearnResult learn_with_progress(app::LearnRequest request, Communicator& comm) {
  TerminalProgress progress("locoid learn", stderr_is_terminal() && comm.root());
  request.on_progress =
      [&progress](
          std::size_t done, std::size_t total, const std::string& unit, const std::string& detail) {
        progress.update(static_cast<double>(done), static_cast<double>(total), unit, {}, detail);
      };
  return app::run_learn(request, comm);
}

// Learns on the ranks mpirun started (each reads every capture, identifies its share of the
// sub-models and receives the others'); rank 0 writes the model and prints.
void run_learn(const LearnFlags& flags) {
  const app::LearnRequest request = to_request(flags);
  run_on_ranks("learn", [&](Communicator& comm) {
    const app::LearnResult result = learn_with_progress(request, comm);
    if (!comm.root()) return;
    print_summary(request, result.model);
    for (const std::string& w : result.warnings) std::cerr << "locoid: warning: " << w << "\n";
  });
}

}  // namespace

void add_learn_command(CLI::App& app) {
  auto f = std::make_shared<LearnFlags>();
  CLI::App* cmd = app.add_subcommand(
      "learn", "Learn the locomotion model (preprocessing, PS, S1..S5) from BVH captures");
  cmd->add_option("BVH", f->request.captures, "training captures (one skeleton)")->required();
  cmd->add_option(
         "-o,--output", f->request.output, "locomotion model file (HDF5, written atomically)")
      ->required();
  cmd->add_option("--orders",
                  f->orders,
                  "orders of preprocessing, ps, s1, s2, s3, s4, s5 (default the paper's)");
  cmd->add_option("--block-rows",
                  f->block_rows,
                  "block rows per sub-model (7 values or one; 0 = identify's default)");
  cmd->add_option("--fps",
                  f->fps,
                  "the models' frame rate: every capture is resampled to it first (default 30; 0 "
                  "keeps the captures' own, which must then agree)");
  cmd->add_option("--state-memory",
                  f->request.options.tuning.gait.state_memory_s,
                  "PS and S1..S5 get rho(A) <= exp(-frame time / this) (seconds)");
  cmd->add_option("--tune",
                  f->request.tune,
                  "NAME=VALUE: set a tuning value, recorded in the model, e.g. "
                  "turn.min_explained=0.4 (docs/locomotion.md, \"Tuning\"; repeatable)");
  cmd->callback([f] { run_learn(*f); });
}

}  // namespace locoid::cli
