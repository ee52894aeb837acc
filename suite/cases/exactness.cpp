// Exactness: noise-free data, where every invariant must be recovered to rounding error.

#include <cstdint>
#include <string>
#include <vector>

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {
namespace {

std::vector<Threshold> exact_thresholds() {
  return {at_most("markov_rel_error", 1e-9),
          at_most("hinf_rel_error", 1e-8),
          at_most("eig_match_error", 1e-6),
          at_most("max_principal_angle_deg", 1e-4),
          at_least("fit_percent_min", 99.999),
          at_most("order_error", 0)};
}

}  // namespace

Notes add_exactness_cases(Battery& battery) {
  struct Shape {
    Eigen::Index n, m, p, samples_min, samples_max;
    bool quick;
  };
  const Shape shapes[] = {{1, 1, 1, 200, 400, true},
                          {4, 2, 3, 300, 600, true},
                          {10, 3, 24, 500, 900, true},
                          {6, 1, 1, 300, 600, false},
                          {3, 4, 1, 300, 600, false},
                          {8, 2, 2, 400, 800, false}};
  std::uint64_t seed = 11;
  for (const Shape& s : shapes) {
    // Appended, not "n" + std::to_string(...): GCC 12 inlines that insert into a false
    // -Wrestrict warning here.
    std::string name = "exactness/n";
    name += std::to_string(s.n) + "-m" + std::to_string(s.m) + "-p" + std::to_string(s.p);
    battery.cases.push_back(variants_case({
        .name = name,
        .group = "exactness",
        .description = "noise-free, K = 3 experiments of unequal length, order given",
        .quick = s.quick,
        .seed = seed++,
        .system = system_spec(s.n, s.m, s.p),
        .experiments = experiment_spec(3, s.samples_min, s.samples_max),
        .variants = {{.options = with_order(s.n)}},
        .thresholds = exact_thresholds(),
    }));
  }
  battery.cases.push_back(variants_case({
      .name = "exactness/auto-order-n6-m2-p3",
      .group = "exactness",
      .description = "noise-free, order chosen by the default rule: must be n exactly",
      .quick = true,
      .seed = seed++,
      .system = system_spec(6, 2, 3),
      .experiments = experiment_spec(3, 300, 600),
      .variants = {{.options = IdentifyOptions{}}},
      .thresholds = exact_thresholds(),
  }));
  return {};
}

}  // namespace locoid::suite
