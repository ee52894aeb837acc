#include "suite/implementations/in_process.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "suite/implementations/foreign_model.hpp"

namespace locoid::suite {
namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", seconds);
  return text;
}

}  // namespace

Implementation in_process_implementation(const std::string& name,
                                         ModelFunction function,
                                         double timeout_seconds) {
  Implementation i;
  i.name = name;
  i.identify = [name, function = std::move(function), timeout_seconds](
                   std::span<const Experiment> experiments, const IdentifyOptions& options) {
    if (experiments.empty()) throw std::invalid_argument(name + ": no experiments");
    const Eigen::Index s = options.block_rows > 0 ? options.block_rows
                                                  : block_rows_default(experiments, options.order);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const auto timed_out = [&](double seconds) {
      return RunError(name + ": the call ran " + seconds_text(seconds) + ", past the limit of " +
                          seconds_text(timeout_seconds) + " per run (impl_timeout)",
                      true,
                      "",
                      "");
    };
    io::ModelFile file;
    try {
      file = function(experiments, options.order, s);
    } catch (const std::exception& e) {
      if (const double seconds = elapsed(); seconds >= timeout_seconds) throw timed_out(seconds);
      throw std::runtime_error(name + ": " + e.what());
    }
    const double seconds = elapsed();
    if (seconds >= timeout_seconds) throw timed_out(seconds);
    Identification out = foreign_identification(file, experiments, options.order, s, name);
    if (out.status_source == "model_file") out.status_source = "implementation";
    // No `seconds` of its own: the run's wall time is used (seconds_source "wall").
    return out;
  };
  return i;
}

}  // namespace locoid::suite
