// Multi-dataset against concatenation: only the former respects each experiment's own x0.

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_multi_dataset_cases(Battery& battery) {
  battery.cases.push_back(variants_case({
      .name = "multi-dataset/vs-concatenation",
      .group = "multi-dataset",
      .description = "noise-free, K = 5 short experiments: multi-dataset is exact, one "
                     "concatenated record is not",
      .quick = true,
      .seed = 51,
      .system = system_spec(4, 2, 3),
      .experiments = experiment_spec(5, 200, 400),
      .variants = {{.label = "multi", .options = with_order(4)},
                   {.label = "concatenated", .options = with_order(4), .concatenate = true}},
      .thresholds = {at_most("multi.markov_rel_error", 1e-9),
                     at_least("concatenated.markov_rel_error", 1e-6)},
  }));
  return {};
}

}  // namespace locoid::suite
