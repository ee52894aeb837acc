// Prints the gait metrics (metrics/gait_metrics.hpp) of BVH files, one table row each: the
// measuring tool behind the figures of docs/locomotion.md and issue 12's table.
//   gait_metrics_tool [--floor-from CAPTURE.bvh | --floor-of MODEL.h5] FILE.bvh...
// --floor-from: the toe joints' floor is that capture's stance height (the median height of
// its still toe frames) instead of each file's own; --floor-of: the locomotion model's training
// floor (LocomotionModel::floor_m), the floor the foot lock and the synthesis suite cases use.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "metrics/gait_metrics.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"
#include "reference/locomotion/foot_lock.hpp"

namespace {

using locoid::metrics::GaitMetrics;

GaitMetrics measure(const std::string& file, const locoid::metrics::GaitParams& params) {
  const locoid::io::BvhFile f = locoid::io::read_bvh(file);
  const locoid::ChainAssignment chains = locoid::assign_chains(f.skeleton, &f.motion);
  const double mpu = locoid::estimate_units(f.skeleton, f.motion, chains).meters_per_unit;
  return locoid::metrics::gait_metrics(f.skeleton, chains, f.motion, mpu, params);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    locoid::metrics::GaitParams params;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--floor-from" && i + 1 < argc) {
        const GaitMetrics m = measure(argv[++i], params);
        params.floor_m = 0.5 * (m.left.floor_m + m.right.floor_m);
      } else if (a == "--floor-of" && i + 1 < argc) {
        params.floor_m = locoid::io::read_locomotion_model(argv[++i]).floor_m;
      } else {
        files.push_back(a);
      }
    }
    std::printf(
        "| file | s | speed m/s | steps | cadence /min | step m | step x cad m/s | ratio | "
        "stance toe R/L cm/s | still R/L %% | knee range deg (first/last 10 s) | "
        "penetration R/L cm | start knee deg / toe cm | end knee deg / toe cm | turn frames | "
        "pelvis into turn deg | lean deg | swing toe R/L cm | no foot down frames |\n");
    for (const std::string& file : files) {
      const GaitMetrics m = measure(file, params);
      std::printf(
          "| %s | %.1f | %.2f | %d | %.0f | %.2f | %.2f | %.2f | %.0f / %.0f | %.0f / %.0f | %.0f "
          "(%.0f / %.0f) | %.1f / %.1f | %.0f / %.0f | %.0f / %.0f | %d | %.1f | %.1f | %.1f / "
          "%.1f | "
          "%d of %zu |\n",
          file.c_str(),
          m.duration_s,
          m.speed_m_s,
          m.steps,
          m.cadence_steps_min,
          m.step_length_m,
          m.step_speed_m_s,
          m.step_speed_ratio,
          m.right.stance_speed_median_cm_s,
          m.left.stance_speed_median_cm_s,
          100 * m.right.still_fraction,
          100 * m.left.still_fraction,
          m.knee_range_deg,
          m.knee_range_first_deg,
          m.knee_range_last_deg,
          m.right.penetration_cm,
          m.left.penetration_cm,
          m.start.knee_max_deg,
          m.start.toe_height_max_cm,
          m.end.knee_max_deg,
          m.end.toe_height_max_cm,
          m.turning_frames,
          m.pelvis_into_turn_deg,
          m.trunk_lean_deg,
          m.right.swing_clearance_cm,
          m.left.swing_clearance_cm,
          m.no_support_frames,
          m.left_series.stance.size());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gait_metrics_tool: %s\n", e.what());
    return 1;
  }
}
