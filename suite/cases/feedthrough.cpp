// Feedthrough off: a system with D = 0, identified with D fixed at 0 and with D estimated.

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_feedthrough_cases(Battery& battery) {
  synthetic::SystemSpec no_d = system_spec(4, 2, 3);
  no_d.feedthrough = false;
  IdentifyOptions fixed = with_order(4);
  fixed.feedthrough = false;
  battery.cases.push_back(variants_case({
      .name = "feedthrough/off",
      .group = "feedthrough",
      .description = "noise-free, true D = 0: D fixed at 0, and D estimated (must be ~0)",
      .quick = true,
      .seed = 52,
      .system = no_d,
      .experiments = experiment_spec(3, 300, 600),
      .variants = {{.label = "fixed", .options = fixed},
                   {.label = "estimated", .options = with_order(4)}},
      .thresholds = {at_most("fixed.markov_rel_error", 1e-9),
                     at_most("fixed.d_max_abs", 0),
                     at_most("estimated.markov_rel_error", 1e-9),
                     at_most("estimated.d_max_abs", 1e-8)},
  }));
  return {};
}

}  // namespace locoid::suite
