#include "app/eval.hpp"

#include <cmath>

#include "app/option_values.hpp"
#include "reference/io/bvh.hpp"

namespace locoid::app {
namespace {

using nlohmann::json;

void check_params(const metrics::FootskateParams& params) {
  require(params.contact_height_m > 0,
          "--contact-height",
          "a height > 0 m",
          std::to_string(params.contact_height_m));
  require(params.skate_speed_m_s > 0,
          "--skate-speed",
          "a speed > 0 m/s",
          std::to_string(params.skate_speed_m_s));
  require(params.moving_average_frames >= 1,
          "--average-frames",
          "an integer >= 1",
          std::to_string(params.moving_average_frames));
}

// NaN (no contact frames, no step, no turn) becomes null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json stats_json(const metrics::AngleStats& s) {
  return {{"mean", s.mean_deg}, {"rms", s.rms_deg}, {"p95", s.p95_deg}, {"max", s.max_deg}};
}

json footskate_json(const metrics::Footskate& f) {
  const auto foot = [](const metrics::FootScore& s) {
    return json{{"ratio", s.skate_ratio},
                {"contact_speed_cm_s", number(s.contact_speed_cm_s)},
                {"contact_frames", s.contact_frames}};
  };
  return {{"ratio", f.skate_ratio},
          {"contact_speed_cm_s", number(f.contact_speed_cm_s)},
          {"left", foot(f.left)},
          {"right", foot(f.right)}};
}

// The walk-level figures (metrics::gait_summary) and each foot's own.
json gait_json(const metrics::GaitMetrics& g) {
  json r;
  for (const auto& [name, value] : metrics::gait_summary(g)) r[name] = number(value);
  const auto foot = [](const metrics::FootGait& f) {
    return json{{"stance_speed_median_cm_s", number(f.stance_speed_median_cm_s)},
                {"still_fraction", f.still_fraction},
                {"stance_fraction", f.stance_fraction},
                {"penetration_cm", f.penetration_cm},
                {"floor_m", f.floor_m}};
  };
  r["right"] = foot(g.right);
  r["left"] = foot(g.left);
  r["speed_m_s"] = g.speed_m_s;
  r["steps"] = g.steps;
  r["turning_frames"] = g.turning_frames;
  return r;
}

json motion_json(const metrics::MotionEvaluation& e) {
  json angles = stats_json(e.joint_angle.all);
  angles["per_joint"] = json::object();
  for (const auto& [name, s] : e.joint_angle.per_joint) angles["per_joint"][name] = stats_json(s);
  angles["per_chain"] = json::object();
  for (const auto& [name, s] : e.joint_angle.per_chain) angles["per_chain"][name] = stats_json(s);
  return {{"joint_angle_deg", angles},
          {"position_error_mm", e.position_error_mm},
          {"footskate", footskate_json(e.footskate)},
          {"gait", gait_json(e.gait)}};
}

// The object `locoid eval` prints for one capture.
json evaluation_json(const metrics::CaptureEvaluation& e) {
  json r;
  r["capture"] = e.capture;
  r["frames"] = e.frames;
  r["speed_m_s"] = e.speed_m_s;
  r["model"] = motion_json(e.model);
  r["model_foot_locked"] = motion_json(e.model_foot_locked);
  r["baseline_mean_pose"] = motion_json(e.baseline_mean_pose);
  r["baseline_nearest_trial"] = motion_json(e.baseline_nearest_trial);
  r["baseline_nearest_trial"]["trial"] = e.nearest_trial;
  r["captured"] = {{"footskate", footskate_json(e.captured_footskate)},
                   {"gait", gait_json(e.captured_gait)}};
  return r;
}

}  // namespace

json EvalResult::to_json() const {
  json out = json::array();
  for (const metrics::CaptureEvaluation& e : evaluations) out.push_back(evaluation_json(e));
  return out.size() == 1 ? out[0] : out;
}

EvalResult run_eval(const EvalRequest& request) {
  check_params(request.params);  // before reading anything
  const std::shared_ptr<const LocomotionModel> model = load_locomotion_model(request.model);
  EvalResult out;
  for (const std::string& file : request.captures) {
    io::BvhFile f = io::read_bvh(file);
    out.evaluations.push_back(metrics::evaluate_capture(
        *model, {file, std::move(f.skeleton), std::move(f.motion)}, request.params));
  }
  return out;
}

}  // namespace locoid::app
