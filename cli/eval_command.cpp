#include "cli/eval_command.hpp"

#include <iostream>
#include <memory>
#include <string>

#include "app/eval.hpp"

namespace locoid::cli {
namespace {

struct EvalFlags {
  app::EvalRequest request;
  std::string model;
};

void run_eval(const EvalFlags& f) {
  app::EvalRequest request = f.request;
  request.model = f.model;
  std::cout << app::run_eval(request).to_json().dump(2) << "\n";
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto f = std::make_shared<EvalFlags>();
  metrics::FootskateParams& params = f->request.params;
  CLI::App* cmd = app.add_subcommand(
      "eval", "Score a locomotion model on held-out captures against two baselines (JSON)");
  cmd->add_option("WALK", f->model, "locomotion model file (from locoid learn)")->required();
  cmd->add_option("BVH", f->request.captures, "held-out captures on the learned skeleton")
      ->required();
  cmd->add_option("--contact-height",
                  params.contact_height_m,
                  "footskate: contact below this height above the clip's floor (m)");
  cmd->add_option("--skate-speed",
                  params.skate_speed_m_s,
                  "footskate: skating above this horizontal foot speed (m/s)");
  cmd->add_option("--average-frames",
                  params.moving_average_frames,
                  "footskate: moving-average window (frames)");
  cmd->callback([f] { run_eval(*f); });
}

}  // namespace locoid::cli
