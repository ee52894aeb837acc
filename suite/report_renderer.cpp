#include "suite/report_renderer.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "suite/implementations/subprocess.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;

const fs::path kPython = "/usr/bin/python3";  // Debian's, with python3-matplotlib
constexpr double kRendererTimeoutSeconds = 300;

/// reports/SCRIPT installed beside the running program (PREFIX/bin/locoid ->
/// PREFIX/share/locoid/reports/), else the one of the source tree the binary was built from.
fs::path reports_script(const std::string& script) {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed =
        exe.parent_path().parent_path() / "share" / "locoid" / "reports" / script;
    if (fs::exists(installed, error)) return installed;
  }
  return fs::path(LOCOID_SOURCE_DIR) / "reports" / script;
}

constexpr const char* kReportScript = "render_report.py";

}  // namespace

std::string reports_command(const std::string& script, const std::vector<std::string>& arguments) {
  // Appended piecewise: GCC 12 at -O3 warns (-Wrestrict, a false positive, GCC PR 105329) on
  // " " + std::string.
  std::string command = shell_quote(kPython.string());
  command += ' ';
  command += shell_quote(reports_script(script).string());
  for (const std::string& a : arguments) {
    command += ' ';
    command += shell_quote(a);
  }
  return command;
}

std::string reports_missing(const std::string& script) {
  if (!fs::exists(kPython)) return kPython.string() + " not found";
  if (const fs::path file = reports_script(script); !fs::exists(file))
    return file.string() + " not found";
  return {};
}

std::string report_command(const fs::path& output_dir) {
  return reports_command(kReportScript, {output_dir.string()});
}

bool render_report(const fs::path& output_dir) {
  const std::string command = report_command(output_dir);
  auto skipped = [&](const std::string& why) {
    std::cerr << "locoid: notice: no HTML report: " << why << " (rerun: " << command << ")\n";
    return false;
  };
  if (const std::string missing = reports_missing(kReportScript); !missing.empty())
    return skipped(missing);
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
