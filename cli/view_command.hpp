/// @file
/// `locoid view WALK.bvh [CAPTURE.bvh ...] -o PAGE.html`: one self-contained HTML page with the
/// walk beside the captures in a 3D player, a filmstrip and their gait figures (app/view.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>

#include "app/view.hpp"

namespace locoid::cli {

/// Registers `view` on `app`.
void add_view_command(CLI::App& app);

/// What `view` and `walk --view` say on stderr: the page written and its files.
void print_view(std::ostream& out, const app::ViewResult& result);

}  // namespace locoid::cli
