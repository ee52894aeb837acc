#include "cli/walk_command.hpp"

#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "app/walk.hpp"
#include "cli/view_command.hpp"

namespace locoid::cli {
namespace {

/// The flags: the request's fields, and those spelled otherwise.
struct WalkFlags {
  app::WalkRequest request;
  std::string model;
  bool no_foot_lock = false;
};

void run_walk(const WalkFlags& f) {
  app::WalkRequest request = f.request;
  request.model = f.model;
  request.synthesis.foot_lock = !f.no_foot_lock;
  const app::WalkResult result = app::run_walk(request);
  const Motion& motion = result.motion;
  if (!result.speed_note.empty()) std::cerr << "locoid: note: walk: " << result.speed_note << "\n";
  std::cerr << "locoid: wrote " << request.output << " (" << motion.frames() << " frames at "
            << std::setprecision(4) << 1.0 / motion.frame_time_s << " fps, initial states "
            << result.initial;
  if (!request.pelvis_from.empty())
    std::cerr << ", " << request.pelvis_from << "'s pelvis trajectory scaled by "
              << result.pelvis_scale;
  std::cerr << ")\n";
  if (request.view.empty()) return;
  for (const std::string& missing : result.view_missing)
    std::cerr << "locoid: notice: the page leaves out training capture " << missing
              << ": no such file here (the model records the paths learn was given)\n";
  print_view(std::cerr, result.view);
}

}  // namespace

void add_walk_command(CLI::App& app) {
  auto f = std::make_shared<WalkFlags>();
  app::WalkRequest& r = f->request;
  CLI::App* cmd = app.add_subcommand(
      "walk", "Synthesize walking along a path (or a captured pelvis trajectory) as BVH");
  cmd->add_option("WALK", f->model, "locomotion model file (from locoid learn)")->required();
  cmd->add_option("--path", r.path_file, "path JSON: lines, arcs, Beziers (see README)");
  cmd->add_option("--pelvis-from",
                  r.pelvis_from,
                  "BVH capture (any skeleton) whose pelvis trajectory drives the model, scaled to "
                  "the training's pelvis height");
  cmd->add_option("--pelvis-window",
                  r.pelvis_window,
                  "START END: walk only these seconds of the --pelvis-from capture (e.g. its "
                  "walking part)")
      ->expected(2);
  cmd->add_option("--start-pose",
                  r.start_pose,
                  "BVH clip on the learned skeleton: initial states by eq. (16) from its first "
                  "frames (default: the training trial nearest in speed)");
  cmd->add_option("-o,--output", r.output, "output BVH (written atomically)")->required();
  cmd->add_option(
      "--speed", r.synthesis.speed_m_s, "walking speed along --path, m/s (default: training mean)");
  cmd->add_option("--fps", r.fps, "output frame rate (default: the model's)");
  cmd->add_option("--view",
                  r.view,
                  "PAGE.html: also write a page (as locoid view) of the walk beside the model's "
                  "training captures, where their files are");
  cmd->add_option("--tune",
                  r.tune,
                  "NAME=VALUE: override a walk-time tuning value the model recorded, e.g. "
                  "foot_lock.contact_height_m=0.04 (docs/locomotion.md, \"Tuning\"; repeatable)");
  cmd->add_flag("--no-foot-lock",
                f->no_foot_lock,
                "write the raw model output, without the foot-contact cleanup");
  cmd->callback([f] { run_walk(*f); });
}

}  // namespace locoid::cli
