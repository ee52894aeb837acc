/// @file
/// Runs the HTML report renderer (reports/render_report.py, matplotlib) on a suite output
/// directory. The C++ side never draws; a missing python3 or renderer, or a renderer failure, is
/// a notice, not an error: results.json stands on its own.
#pragma once

#include <filesystem>
#include <string>

namespace locoid::suite {

/// The renderer's command for `output_dir` (python3 and the script from the source tree the
/// binary was built from).
std::string report_command(const std::filesystem::path& output_dir);

/// Runs it (5 minute limit). On success prints how to open OUT/index.html on stdout; otherwise
/// one line on stderr saying why it was skipped and the command to rerun. Returns success.
bool render_report(const std::filesystem::path& output_dir);

}  // namespace locoid::suite
