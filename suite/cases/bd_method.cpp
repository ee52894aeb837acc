// B and D by joint least squares beside eq. (11), exact and under noise.

#include <vector>

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_bd_method_cases(Battery& battery) {
  IdentifyOptions eq11 = with_order(4);
  eq11.bd = BdMethod::kEq11;
  const std::vector<Variant> variants = {{.label = "ls", .options = with_order(4)},
                                         {.label = "eq11", .options = eq11}};
  battery.cases.push_back(variants_case({
      .name = "bd-method/exact",
      .group = "bd-method",
      .description = "noise-free: joint least squares and eq. (11) must both be exact",
      .quick = true,
      .seed = 53,
      .system = system_spec(4, 2, 3),
      .experiments = experiment_spec(3, 300, 600),
      .variants = variants,
      .thresholds = {at_most("ls.markov_rel_error", 1e-9), at_most("eq11.markov_rel_error", 1e-9)},
  }));
  battery.cases.push_back(variants_case({
      .name = "bd-method/snr20",
      .group = "bd-method",
      .description = "20 dB: joint least squares beside eq. (11)",
      .quick = false,
      .seed = 54,
      .system = system_spec(4, 2, 3),
      .experiments = experiment_spec(5, 1000, 1000, 20),
      .variants = variants,
      .thresholds = {at_most("ls.markov_rel_error", 0.2), at_most("eq11.markov_rel_error", 0.2)},
  }));
  return {};
}

}  // namespace locoid::suite
