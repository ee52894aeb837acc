#include "suite/report_renderer.hpp"

#include <iostream>

#include "suite/implementations/subprocess.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;

const fs::path kPython = "/usr/bin/python3";  // Debian's, with python3-matplotlib
const fs::path kRenderer = fs::path(LOCOID_SOURCE_DIR) / "reports/render_report.py";
constexpr double kRendererTimeoutSeconds = 300;

}  // namespace

std::string report_command(const fs::path& output_dir) {
  return shell_quote(kPython.string()) + " " + shell_quote(kRenderer.string()) + " " +
         shell_quote(output_dir.string());
}

bool render_report(const fs::path& output_dir) {
  const std::string command = report_command(output_dir);
  auto skipped = [&](const std::string& why) {
    std::cerr << "locoid: notice: no HTML report: " << why << " (rerun: " << command << ")\n";
    return false;
  };
  if (!fs::exists(kPython)) return skipped(kPython.string() + " not found");
  if (!fs::exists(kRenderer)) return skipped(kRenderer.string() + " not found");
  std::cout.flush();
  const CommandOutcome outcome = run_shell_command(command, kRendererTimeoutSeconds, {});
  if (!outcome.succeeded())
    return skipped("the renderer " + describe(outcome, kRendererTimeoutSeconds));
  const fs::path index = fs::absolute(output_dir / "index.html").lexically_normal();
  if (!fs::exists(index)) return skipped("the renderer wrote no " + index.string());
  std::cout << "report: file://" << index.string() << '\n';
  return true;
}

}  // namespace locoid::suite
