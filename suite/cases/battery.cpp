#include "suite/cases/battery.hpp"

#include "suite/cases/groups.hpp"

namespace locoid::suite {

std::string missing_data_note(const std::string& cases,
                              const std::string& what,
                              const std::optional<std::filesystem::path>& data_dir,
                              const std::filesystem::path& folder) {
  const std::string how = " (scripts/fetch_data.sh downloads them; docs/data.md)";
  if (!data_dir) return cases + " skipped: no data folder was found for " + what + how;
  return cases + " skipped: " + what + " are not in " + (*data_dir / folder).string() + how;
}

Battery builtin_battery(const std::optional<std::filesystem::path>& data_dir) {
  // The battery's order: results.json, the summary table and the baselines list cases in it.
  constexpr Notes (*kGroups[])(Battery&) = {add_exactness_cases,
                                            add_consistency_cases,
                                            add_noise_cases,
                                            add_multi_dataset_cases,
                                            add_feedthrough_cases,
                                            add_bd_method_cases,
                                            add_x0_method_cases,
                                            add_order_selection_cases,
                                            add_stability_cases,
                                            add_output_only_cases,
                                            add_daisy_cases,
                                            add_locomotion_cases,
                                            add_synthesis_cases,
                                            add_generality_cases};
  Battery battery;
  battery.data_dir = data_dir;
  for (const auto add : kGroups) {
    const Notes notes = add(battery);
    battery.notes.insert(battery.notes.end(), notes.begin(), notes.end());
  }
  return battery;
}

}  // namespace locoid::suite
