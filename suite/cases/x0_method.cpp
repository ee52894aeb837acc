// x0 by least squares over the whole record beside eq. (16) from its first s samples.

#include <map>
#include <string>
#include <vector>

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_x0_method_cases(Battery& battery) {
  IdentifyOptions eq16 = with_order(4);
  eq16.x0 = X0Method::kEq16;
  const std::vector<Variant> variants = {{.label = "ls", .options = with_order(4)},
                                         {.label = "eq16", .options = eq16}};
  battery.cases.push_back(variants_case({
      .name = "x0-method/exact",
      .group = "x0-method",
      .description = "noise-free: x0 by least squares and by eq. (16) must both fit exactly",
      .quick = true,
      .seed = 55,
      .system = system_spec(4, 2, 3),
      .experiments = experiment_spec(3, 300, 600),
      .variants = variants,
      .thresholds = {at_least("ls.fit_percent_min", 99.999),
                     at_least("eq16.fit_percent_min", 99.999)},
  }));
  // Short records with large initial states, so that x0 matters for the fit.
  synthetic::ExperimentSpec short_records = experiment_spec(5, 150, 150, 20);
  short_records.x0_scale = 10;
  battery.cases.push_back(variants_case({
      .name = "x0-method/snr20",
      .group = "x0-method",
      .description = "20 dB, K = 5 x N = 150, x0 ~ N(0, 100 I): x0 from the whole record beside "
                     "eq. (16) from the first s samples",
      .quick = false,
      .seed = 56,
      .system = system_spec(4, 2, 3),
      .experiments = short_records,
      .variants = variants,
      .thresholds = {at_least("ls.fit_percent_mean", 80), at_least("fit_gain_ls_over_eq16", -0.1)},
      .reported = {"eq16.fit_percent_mean"},
      .derive =
          [](std::map<std::string, double>& scores) {
            scores["fit_gain_ls_over_eq16"] =
                scores["ls.fit_percent_mean"] - scores["eq16.fit_percent_mean"];
          },
  }));
  return {};
}

}  // namespace locoid::suite
