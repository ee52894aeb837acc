#include "cli/identify_command.hpp"

#include <chrono>
#include <cstdint>
#include <ctime>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "cli/mpi_launch.hpp"
#include "cli/option_values.hpp"
#include "reference/ident/communicator.hpp"
#include "reference/io/dataset_reader.hpp"
#include "reference/io/model_file_attributes.hpp"

namespace locoid::cli {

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
  check_chunk_samples(o.chunk_samples);
  options.chunk_samples = o.chunk_samples;
  options.feedthrough = !o.no_feedthrough;
  options.remove_operating_point = o.remove_mean;
  return options;
}

namespace {

// Per rank: samples read, bytes sent to the other ranks, wall and CPU time (the CPU time says how
// the work was split even on a loaded machine), gathered on rank 0 (each rank fills its own column
// of the sum) and printed there, one line per rank.
void report_traffic(Communicator& comm, std::uint64_t bytes_read, double wall, double cpu) {
  Eigen::MatrixXd columns = Eigen::MatrixXd::Zero(4, comm.size());
  columns.col(comm.rank()) << static_cast<double>(bytes_read),
      static_cast<double>(comm.bytes_sent()), wall, cpu;
  reduce_sum(comm, columns);
  if (!comm.root()) return;
  for (int k = 0; k < comm.size(); ++k)
    std::cerr << "locoid: rank " << k << " of " << comm.size() << ": read "
              << static_cast<std::uint64_t>(columns(0, k)) << " bytes of samples, sent "
              << static_cast<std::uint64_t>(columns(1, k)) << " bytes to other ranks, "
              << columns(2, k) << " s wall, " << columns(3, k) << " s CPU\n";
}

// Identifies on the ranks of comm (one: SerialCommunicator); rank 0 writes the model.
void identify_and_write(const IdentifyCommandOptions& o,
                        const IdentifyOptions& options,
                        Communicator& comm) {
  // The samples are read chunk by chunk while identifying: memory does not grow with N. Every
  // rank opens the file (its structure only) and reads just its share of the samples.
  const io::DatasetReader dataset(o.dataset);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();  // this process's CPU time, all threads
  const IdentifyResult result = identify(dataset, options, comm);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  if (o.verbose) report_traffic(comm, dataset.bytes_read(), wall, cpu);
  if (!comm.root()) return;
  io::ModelFile model = io::make_model_file(result, options, wall);
  io::write_model(o.output, model);
  for (const std::string& warning : result.warnings)
    std::cerr << "locoid: warning: identify: " << warning << '\n';
  if (result.status != IdentifyStatus::kSuccess)
    std::cerr << "locoid: warning: " << o.output << " written with status "
              << to_string(result.status) << ": " << result.message << '\n';
}

void run_identify(const IdentifyCommandOptions& o) {
  const IdentifyOptions options = to_identify_options(o);  // validate before reading anything
  run_on_ranks("identify", [&](Communicator& comm) { identify_and_write(o, options, comm); });
}

}  // namespace

void add_identify_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("identify", "Identify one LTI model from a dataset file");
  auto o = std::make_shared<IdentifyCommandOptions>();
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
