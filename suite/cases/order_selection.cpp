// Order selection: n = 15 under noise, the default noise-floor rule beside SLICOT's largest gap.

#include <cstdint>
#include <map>
#include <string>

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_order_selection_cases(Battery& battery) {
  synthetic::SystemSpec system = system_spec(15, 2, 4);
  system.min_pole_radius = 0.5;
  system.max_pole_radius = 0.9;
  IdentifyOptions noise_floor;  // order auto
  noise_floor.order_rule = OrderRule::kNoiseFloor;
  IdentifyOptions largest_gap;
  largest_gap.order_rule = OrderRule::kLargestGap;
  // Not every one of the 15 modes rises above the noise (the weakest decay fast), so the chosen
  // order itself is reported, not judged. Judged: the default rule's model is at least as good
  // as the largest-gap rule's, and its Markov error stays below a bound per noise level.
  struct Level {
    double snr_db, max_markov_rel_error;
  };
  const Level levels[] = {{30, 0.01}, {20, 0.05}, {10, 0.1}};
  const DeriveScores ratio = [](std::map<std::string, double>& scores) {
    scores["markov_ratio_noise_floor_to_largest_gap"] =
        scores["noise-floor.markov_rel_error"] / scores["largest-gap.markov_rel_error"];
  };
  std::uint64_t seed = 41;
  for (const Level& level : levels) {
    const int snr = static_cast<int>(level.snr_db);
    battery.cases.push_back(variants_case({
        .name = "order-selection/snr" + std::to_string(snr) + "-n15",
        .group = "order-selection",
        .description = "n = 15 at " + std::to_string(snr) +
                       " dB, K = 5 x N = 1000: the default noise-floor rule beside SLICOT's "
                       "largest gap",
        .quick = snr == 20,
        .seed = seed++,
        .system = system,
        .experiments = experiment_spec(5, 1000, 1000, level.snr_db),
        .variants = {{.label = "noise-floor", .options = noise_floor},
                     {.label = "largest-gap", .options = largest_gap}},
        .thresholds = {at_most("noise-floor.markov_rel_error", level.max_markov_rel_error),
                       at_most("markov_ratio_noise_floor_to_largest_gap", 1.0)},
        .reported = {"noise-floor.order", "largest-gap.order", "largest-gap.markov_rel_error"},
        .derive = ratio,
    }));
  }
  return {};
}

}  // namespace locoid::suite
