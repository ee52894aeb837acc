#include "cli/view_command.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

namespace locoid::cli {

void print_view(std::ostream& out, const app::ViewResult& result) {
  const app::ViewFile& walk = result.files.front();
  out << "locoid: wrote " << result.page << " (" << walk.file << ": " << walk.frames << " frames, "
      << std::setprecision(3) << walk.duration_s << " s";
  if (result.files.size() > 1) out << ", beside " << result.files.size() - 1 << " captures";
  out << "; open file://" << std::filesystem::absolute(result.page).lexically_normal().string()
      << ")\n";
}

void add_view_command(CLI::App& app) {
  auto request = std::make_shared<app::ViewRequest>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write one HTML page to look at a walk: a 3D player beside captures, a filmstrip and the "
      "gait figures");
  cmd->add_option("WALK", request->walk, "the BVH to look at (e.g. from locoid walk)")->required();
  cmd->add_option("CAPTURE",
                  request->captures,
                  "BVH captures shown beside it (any skeleton, unit and frame rate)");
  cmd->add_option("-o,--output", request->output, "the HTML page (written atomically)")->required();
  cmd->callback([request] { print_view(std::cerr, app::run_view(*request)); });
}

}  // namespace locoid::cli
