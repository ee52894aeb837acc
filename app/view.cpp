#include "app/view.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "reference/io/atomic_file.hpp"
#include "reference/io/bvh.hpp"
#include "reference/skeleton/chains.hpp"
#include "suite/implementations/subprocess.hpp"
#include "suite/report_renderer.hpp"
#include "suite/results/motion_json.hpp"
#include "suite/results/score_json.hpp"

namespace locoid::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kRenderer = "render_view.py";
// Drawing ten captures' filmstrips and inlining three.js takes a few seconds; the limit allows
// for a loaded machine.
constexpr double kRendererTimeoutS = 300;
constexpr int kMinFrames = 3;  // gait_metrics' minimum (central differences of the feet)

/// One file read and measured; every failure names the file.
ViewFile measure(const std::string& file, const std::string& role) {
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    throw std::invalid_argument(
        "view: " + file + ": expected a BVH file, found " +
        (fs::exists(file, error) ? "something that is not a file" : "no such file") +
        " (hint: check the path; captures are BVH files of any skeleton)");
  const io::BvhFile bvh = io::read_bvh(file);  // io::FileError naming the file and line
  if (bvh.motion.frames() < kMinFrames)
    throw std::invalid_argument("view: " + file + ": expected a motion of at least " +
                                std::to_string(kMinFrames) + " frames, found " +
                                std::to_string(bvh.motion.frames()) +
                                " (hint: a BVH with its MOTION section, e.g. from locoid walk)");
  ViewFile out;
  out.file = file;
  out.role = role;
  out.frames = bvh.motion.frames();
  out.frame_time_s = bvh.motion.frame_time_s;
  out.duration_s = bvh.motion.frame_time_s * (bvh.motion.frames() - 1);
  try {
    const ChainAssignment chains = assign_chains(bvh.skeleton, &bvh.motion);
    const UnitsEstimate units = estimate_units(bvh.skeleton, bvh.motion, chains);
    out.meters_per_unit = units.meters_per_unit;
    out.unit = units.unit;
    out.gait = metrics::gait_metrics(bvh.skeleton, chains, bvh.motion, units.meters_per_unit);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("view: " + file + ": " + e.what());
  }
  // The floor of the filmstrip: the feet's mean stance height, so every figure stands on y = 0.
  out.floor_m = 0.5 * (out.gait.left.floor_m + out.gait.right.floor_m);
  out.filmstrip = suite::filmstrip_json(bvh.skeleton, bvh.motion, out.meters_per_unit, out.floor_m);
  out.skeleton = suite::skeleton_json(bvh.skeleton);
  return out;
}

/// A private temporary beside `near` (removed by the destructor): the renderer's input and log.
struct Temporary {
  fs::path path;
  Temporary(const fs::path& near, const std::string& suffix) {
    std::string name(1, '.');  // hidden; appended, not "." + name (GCC 12's -Wrestrict)
    name += near.filename().string();
    name += '.';
    name += std::to_string(::getpid());
    name += suffix;
    path = fs::absolute(near).parent_path() / name;
  }
  ~Temporary() {
    std::error_code ignored;
    fs::remove(path, ignored);
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
};

/// The renderer's last line on stderr (its one-line error), or "" for none.
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

void check_view_output(const std::string& output, const std::string& flag) {
  if (output.empty())
    throw std::invalid_argument("view: expected " + flag + " PAGE.html, got no page name");
  if (fs::path(output).extension() != ".html")
    throw std::invalid_argument("view: " + flag + " " + output +
                                ": expected a page name ending in .html, found '" +
                                fs::path(output).extension().string() +
                                "' (hint: page.html; the page is one self-contained HTML file)");
}

json gait_figures_json(const metrics::GaitMetrics& g) {
  const auto n = [](double v) { return suite::number_or_null(v); };
  json knee = json::array();
  for (double v : g.knee_range_per_stride_deg) knee.push_back(n(v));
  const auto foot = [&](const metrics::FootGait& f) {
    return json{{"stance_speed_median_cm_s", n(f.stance_speed_median_cm_s)},
                {"still_fraction", n(f.still_fraction)},
                {"swing_clearance_cm", n(f.swing_clearance_cm)},
                {"swings", f.swings}};
  };
  const auto frames = static_cast<double>(g.left_series.stance.size());
  return {{"speed_m_s", n(g.speed_m_s)},
          {"steps", g.steps},
          {"cadence_steps_min", n(g.cadence_steps_min)},
          {"step_length_m", n(g.step_length_m)},
          {"knee_range_deg", n(g.knee_range_deg)},
          {"knee_range_per_stride_deg", knee},
          {"no_support_frames", std::lround(g.airborne_fraction * frames)},
          {"no_support_fraction", n(g.airborne_fraction)},
          {"left", foot(g.left)},
          {"right", foot(g.right)}};
}

json view_data(const std::vector<ViewFile>& files) {
  json out = {{"schema", "locoid-view"}, {"version", 1}, {"files", json::array()}};
  for (const ViewFile& f : files)
    out["files"].push_back({{"file", f.file},
                            {"path", fs::absolute(f.file).lexically_normal().string()},
                            {"role", f.role},
                            {"frames", f.frames},
                            {"frame_time_s", f.frame_time_s},
                            {"duration_s", f.duration_s},
                            {"meters_per_unit", f.meters_per_unit},
                            {"unit", f.unit},
                            {"floor_m", f.floor_m},
                            {"skeleton", f.skeleton},
                            {"filmstrip", f.filmstrip},
                            {"gait", gait_figures_json(f.gait)}});
  return out;
}

ViewResult run_view(const ViewRequest& request) {
  if (request.walk.empty())
    throw std::invalid_argument("view: expected a WALK.bvh to look at, got none");
  check_view_output(request.output, "-o");
  ViewResult out;
  out.files.push_back(measure(request.walk, "walk"));
  for (const std::string& c : request.captures) out.files.push_back(measure(c, "capture"));
  if (const std::string missing = suite::reports_missing(kRenderer); !missing.empty())
    throw std::runtime_error("view: cannot draw " + request.output + ": " + missing +
                             " (hint: apt-get install python3 python3-matplotlib libjs-three, or "
                             "scripts/bootstrap.sh)");
  const Temporary data(request.output, ".view.json"), log(request.output, ".view.log");
  io::write_text_atomic(data.path, view_data(out.files).dump());
  const std::string command =
      suite::reports_command(kRenderer, {data.path.string(), "-o", request.output});
  const suite::CommandOutcome outcome =
      suite::run_shell_command(command, kRendererTimeoutS, log.path);
  if (!outcome.succeeded()) {
    const std::string said = last_line(log.path);
    throw std::runtime_error("view: " + request.output + ": the page renderer " +
                             suite::describe(outcome, kRendererTimeoutS) +
                             (said.empty() ? "" : ": " + said) + " (no page written)");
  }
  out.page = request.output;
  return out;
}

}  // namespace locoid::app
