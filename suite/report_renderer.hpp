/// @file
/// Runs the HTML report renderer (reports/render_report.py, matplotlib) on a suite output
/// directory. The C++ side never draws; a missing python3 or renderer, or a renderer failure, is
/// a notice, not an error: results.json stands on its own.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace locoid::suite {

/// The command that runs reports/SCRIPT with `arguments` (each quoted for /bin/sh): Debian's
/// python3 and the script installed beside the running program (PREFIX/share/locoid/reports/,
/// cmake --install and the .deb), else the one of the source tree the binary was built from.
/// Shared by the suite's report (render_report.py) and `locoid view` (render_view.py).
std::string reports_command(const std::string& script, const std::vector<std::string>& arguments);

/// Why reports/SCRIPT cannot run here (python3 or the script missing), or "" when it can.
std::string reports_missing(const std::string& script);

/// The renderer's command for `output_dir`.
std::string report_command(const std::filesystem::path& output_dir);

/// Runs it (5 minute limit). On success prints how to open OUT/index.html on stdout; otherwise
/// one line on stderr saying why it was skipped and the command to rerun. Returns success.
bool render_report(const std::filesystem::path& output_dir);

}  // namespace locoid::suite
