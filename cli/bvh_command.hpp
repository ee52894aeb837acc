/// @file
/// `locoid bvh info FILE` and `locoid bvh convert IN -o OUT [--fps F] [--order ORDER]`.
///
/// info lists the joints (with their channels), the naming style recognised, the pelvis and the
/// five chains with their joints (DESIGN.md section 2.6), the dropped joints and why, the frames,
/// the frame time and the estimated length unit (from the hip height).
/// convert reads IN, optionally resamples it to F frames per second (slerp) and/or rewrites
/// every 3-axis joint's rotation channels in ORDER (e.g. ZXY), and writes OUT atomically.
/// Errors are thrown (locoid::io::FileError, std::invalid_argument); the main prints one line.
#pragma once

#include <CLI/CLI.hpp>

namespace locoid::cli {

/// Registers `bvh` with its subcommands `info` and `convert` on `app`.
void add_bvh_command(CLI::App& app);

}  // namespace locoid::cli
