// Stability enforcement: poles at radius 0.98-0.999, 10-20 dB, one short record, where
// unconstrained PO-MOESP returns unstable models. Each case runs none, lmi, cg and pad on the
// same data; the enforced ones must be stable, and the scores give the loss of fit, the
// H-infinity error and the time.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "suite/cases/builders.hpp"
#include "suite/cases/groups.hpp"

namespace locoid::suite {

Notes add_stability_cases(Battery& battery) {
  std::vector<Variant> variants;
  for (StabilityMethod method : {StabilityMethod::kNone,
                                 StabilityMethod::kLmi,
                                 StabilityMethod::kConstraintGeneration,
                                 StabilityMethod::kPad}) {
    Variant v{.label = to_string(method), .options = with_order(4)};
    v.options.stability = method;
    variants.push_back(v);
  }
  const double snrs[] = {10, 15, 20};
  for (std::uint64_t k = 0; k < 6; ++k) {
    synthetic::SystemSpec system = system_spec(4, 1, 2);
    system.min_pole_radius = 0.98;
    system.max_pole_radius = 0.999;
    const double snr = snrs[k % 3];
    const Eigen::Index samples = k < 3 ? 100 : 200;
    battery.cases.push_back(variants_case({
        .name = "stability/r0.98-0.999-snr" + std::to_string(static_cast<int>(snr)) + "-N" +
                std::to_string(samples) + "-" + std::to_string(k),
        .group = "stability",
        .description = "lightly damped poles, short noisy record: none beside lmi, cg and pad",
        .quick = k == 0,
        .seed = 60 + k,
        .system = system,
        .experiments = experiment_spec(1, samples, samples, snr),
        .variants = variants,
        .thresholds = {at_most("lmi.spectral_radius", 0.999 + 1e-9),
                       at_most("cg.spectral_radius", 0.999 + 1e-9),
                       at_most("pad.spectral_radius", 1 - 1e-12)},
        .reported = {"none.spectral_radius",
                     "none_unstable",
                     "none.hinf_rel_error",
                     "lmi.hinf_rel_error",
                     "cg.hinf_rel_error",
                     "pad.hinf_rel_error",
                     "none.fit_percent_mean",
                     "lmi.fit_percent_mean",
                     "cg.fit_percent_mean",
                     "pad.fit_percent_mean"},
        .derive =
            [](std::map<std::string, double>& scores) {
              scores["none_unstable"] = scores["none.spectral_radius"] >= 1 ? 1.0 : 0.0;
            },
    }));
  }
  return {};
}

}  // namespace locoid::suite
