/// @file
/// `view`: one self-contained HTML page to look at a walk without Blender: the 3D player (the
/// walk beside captures on one floor, each with its own skeleton and frame rate, on one clock in
/// seconds), a side-view filmstrip (walk row above the capture rows) and the gait figures of
/// each file (metrics/gait_metrics.hpp). The figures are measured here; the page is drawn by
/// reports/render_view.py (matplotlib, three.js from Debian's libjs-three, inlined), which
/// writes it atomically. What `locoid view` and `locoid walk --view` (cli/) run.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/gait_metrics.hpp"

namespace locoid::app {

struct ViewRequest {
  std::string walk = {};                   ///< the BVH to look at (e.g. from locoid walk)
  std::vector<std::string> captures = {};  ///< BVHs beside it: any skeleton, unit, frame rate
  std::string output = {};                 ///< the HTML page to write
};

/// What the page shows of one file.
struct ViewFile {
  std::string file = {};
  std::string role = {};  ///< "walk" or "capture"
  int frames = 0;
  double frame_time_s = 0;
  double duration_s = 0;  ///< (frames - 1) frame times: the player's clip length
  double meters_per_unit = 1;
  std::string unit = {};
  metrics::GaitMetrics gait = {};  ///< on the file's own floor (each foot's stance height)
  double floor_m = 0;              ///< the feet's mean stance height (Y, metres)
  nlohmann::json filmstrip = {};   ///< suite::filmstrip_json, the floor at y = 0
  nlohmann::json skeleton = {};    ///< suite::skeleton_json
};

struct ViewResult {
  std::vector<ViewFile> files = {};  ///< the walk, then the captures, in order
  std::string page = {};             ///< the page written
};

/// Checks a page name before any work (std::invalid_argument naming `flag`: empty, or not
/// ending in .html).
void check_view_output(const std::string& output, const std::string& flag);

/// The page's figures of one file, by name (docs/view.md): the ones render_view.py tabulates
/// and embeds in the page's data.
nlohmann::json gait_figures_json(const metrics::GaitMetrics& gait);

/// The data render_view.py draws the page from (docs/view.md, "The page's data").
nlohmann::json view_data(const std::vector<ViewFile>& files);

/// Checks the request (std::invalid_argument: no walk, check_view_output on `output`),
/// reads and measures every file (std::invalid_argument naming the file: missing, not a BVH,
/// fewer than 3 frames, no legs), then runs render_view.py, which writes `output` through a
/// temporary file and a rename (std::runtime_error with its message when it fails).
ViewResult run_view(const ViewRequest& request);

}  // namespace locoid::app
