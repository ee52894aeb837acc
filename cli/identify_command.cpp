#include "cli/identify_command.hpp"

#include <iostream>
#include <memory>
#include <string>

#include "app/identify.hpp"
#include "app/option_values.hpp"
#include "cli/mpi_launch.hpp"
#include "cli/progress.hpp"

namespace locoid::cli {
namespace {

/// The flags as given (strings where the flag takes a spelling or "auto").
struct IdentifyFlags {
  std::string dataset, output;
  std::string order = "auto", block_rows = "auto";
  std::string order_rule = "noise-floor", bd = "ls", x0 = "ls", rfactor = "auto";
  std::string stability = "auto";
  double stability_margin = 1e-3;
  int threads = 1;
  Eigen::Index chunk_samples = kDefaultChunkSamples;
  bool no_feedthrough = false, remove_mean = false, verbose = false;
};

app::IdentifyRequest to_request(const IdentifyFlags& f) {
  app::IdentifyRequest r;
  r.dataset = f.dataset;
  r.output = f.output;
  r.measure_traffic = f.verbose;
  IdentifyOptions& o = r.options;
  o.order = app::parse_order(f.order, "--order");
  o.block_rows = app::parse_block_rows(f.block_rows, "--block-rows");
  o.order_rule = app::parse_order_rule(f.order_rule);
  o.bd = app::parse_bd_method(f.bd);
  o.x0 = app::parse_x0_method(f.x0);
  o.rfactor = app::parse_rfactor(f.rfactor);
  o.stability = app::parse_stability(f.stability);
  o.stability_margin = f.stability_margin;
  o.threads = f.threads;
  o.chunk_samples = f.chunk_samples;
  o.feedthrough = !f.no_feedthrough;
  o.remove_operating_point = f.remove_mean;
  return r;
}

// Per rank: samples read, bytes sent to the other ranks, wall and CPU time (the CPU time says how
// the work was split even on a loaded machine), one line per rank.
void print_traffic(const std::vector<app::RankTraffic>& traffic) {
  const std::size_t ranks = traffic.size();
  for (std::size_t k = 0; k < ranks; ++k)
    std::cerr << "locoid: rank " << k << " of " << ranks << ": read " << traffic[k].bytes_read
              << " bytes of samples, sent " << traffic[k].bytes_sent << " bytes to other ranks, "
              << traffic[k].wall_s << " s wall, " << traffic[k].cpu_s << " s CPU\n";
}

// On a terminal, the samples read in passes over the file (every stage of identify reads it
// once; a few boundary samples make the count run slightly ahead of whole passes). One process
// only: a rank reads just its own experiments, not the whole file a pass counts.
// Elsewhere the file is read as it is, uncounted.
app::IdentifyResult identify_with_progress(app::IdentifyRequest request, Communicator& comm) {
  const bool shown = stderr_is_terminal() && comm.size() == 1;
  TerminalProgress progress("locoid identify", shown);
  if (shown)
    request.on_samples_read = [&progress](std::uint64_t read, std::uint64_t per_pass) {
      const std::uint64_t pass = (read + per_pass - 1) / per_pass;  // 1 while read <= per_pass
      progress.update(static_cast<double>(read - (pass - 1) * per_pass),
                      static_cast<double>(per_pass),
                      "samples",
                      "pass " + std::to_string(pass));
    };
  return app::run_identify(request, comm);
}

void run_identify(const IdentifyFlags& flags) {
  const app::IdentifyRequest request = to_request(flags);
  app::check_identify_options(request.options);  // before mpirun's ranks read anything
  run_on_ranks("identify", [&](Communicator& comm) {
    const app::IdentifyResult result = identify_with_progress(request, comm);
    if (!comm.root()) return;
    print_traffic(result.traffic);
    for (const std::string& warning : result.warnings)
      std::cerr << "locoid: warning: identify: " << warning << '\n';
    if (result.status != IdentifyStatus::kSuccess)
      std::cerr << "locoid: warning: " << request.output << " written with status "
                << to_string(result.status) << ": " << result.message << '\n';
  });
}

}  // namespace

void add_identify_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("identify", "Identify one LTI model from a dataset file");
  auto o = std::make_shared<IdentifyFlags>();
  cmd->add_option("dataset", o->dataset, "the dataset file (.h5)")->required();
  cmd->add_option("-o,--output", o->output, "the model file to write (.h5)")->required();
  cmd->add_option("--order", o->order, "n, a positive integer, or auto")->capture_default_str();
  cmd->add_option("--block-rows", o->block_rows, "s, a positive integer > n, or auto")
      ->capture_default_str();
  cmd->add_option(
         "--order-rule", o->order_rule, "noise-floor|largest-gap|validation (with --order auto)")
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
  cmd->add_option("--chunk-samples",
                  o->chunk_samples,
                  "samples read and held at a time by every stage (memory independent of N)")
      ->capture_default_str();
  cmd->add_flag("--verbose",
                o->verbose,
                "print per rank the bytes of samples read and sent to the other ranks, wall and "
                "CPU time (stderr)");
  cmd->callback([o] { run_identify(*o); });
}

}  // namespace locoid::cli
