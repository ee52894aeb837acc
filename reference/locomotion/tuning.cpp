#include "reference/locomotion/tuning.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace locoid {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr TuningStage kLearn = TuningStage::kLearn;
constexpr TuningStage kWalk = TuningStage::kWalk;

// One field: its name, unit, stage, range and where it lives in the struct.
#define LOCOID_TUNING(group, field, unit, stage, lo, hi, lo_closed)   \
  TuningField {                                                       \
#group "." #field, unit, stage, lo, hi, lo_closed,                \
        [](LocomotionTuning & t) -> double& { return t.group.field; } \
  }

std::string number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string range_text(const TuningField& f) {
  std::ostringstream o;
  o << (f.lo_closed ? "[" : "(") << f.lo << ", " << f.hi << (std::isinf(f.hi) ? ")" : "]");
  if (!f.unit.empty()) o << ' ' << f.unit;
  return o.str();
}

// A band's ends, which must be ordered.
struct Band {
  std::string_view lo, hi;
};
constexpr Band kBands[] = {{"gait.step_band_min_hz", "gait.step_band_max_hz"},
                           {"oscillator.trial_ratio_min", "oscillator.trial_ratio_max"},
                           {"warmup.shortest_lag_strides", "warmup.longest_lag_strides"}};

}  // namespace

const std::vector<TuningField>& tuning_fields() {
  static const std::vector<TuningField> fields = {
      LOCOID_TUNING(gait, step_band_min_hz, "Hz", kLearn, 0, kInf, false),
      LOCOID_TUNING(gait, step_band_max_hz, "Hz", kLearn, 0, kInf, false),
      LOCOID_TUNING(gait, cutoff_per_step_frequency, "", kLearn, 0, 1, false),
      LOCOID_TUNING(gait, state_memory_s, "s", kLearn, 0, kInf, false),
      LOCOID_TUNING(turn, balance, "", kLearn, 0, 0.5, true),
      LOCOID_TUNING(turn, min_explained, "", kLearn, 0, 1, true),
      LOCOID_TUNING(turn, min_turn_rate_rad_s, "rad/s", kLearn, 0, kInf, true),
      LOCOID_TUNING(turn, min_turn_s, "s", kLearn, 0, kInf, true),
      LOCOID_TUNING(oscillator, step_frequency_speed_exponent, "", kWalk, 0, 1, true),
      LOCOID_TUNING(oscillator, trial_ratio_min, "", kWalk, 0, kInf, false),
      LOCOID_TUNING(oscillator, trial_ratio_max, "", kWalk, 0, kInf, false),
      LOCOID_TUNING(oscillator, trial_ratio_coarse_step, "", kWalk, 0, 1, false),
      LOCOID_TUNING(oscillator, trial_ratio_fine_step, "", kWalk, 0, 1, false),
      LOCOID_TUNING(warmup, path_strides, "strides", kWalk, 0, 100, true),
      LOCOID_TUNING(warmup, pelvis_strides, "strides", kWalk, 0, 100, true),
      LOCOID_TUNING(warmup, shortest_lag_strides, "strides", kWalk, 0, kInf, false),
      LOCOID_TUNING(warmup, longest_lag_strides, "strides", kWalk, 0, kInf, false),
      LOCOID_TUNING(warmup, start_window_s, "s", kWalk, 0, kInf, false),
      LOCOID_TUNING(walk_check, pelvis_path_tolerance_m, "m", kWalk, 0, kInf, false),
      LOCOID_TUNING(walk_check, training_range_margin_rad, "rad", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, contact_height_m, "m", kWalk, 0, kInf, false),
      LOCOID_TUNING(foot_lock, contact_speed_fraction, "", kWalk, 0, kInf, false),
      LOCOID_TUNING(foot_lock, floor_contact_height_m, "m", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, floor_contact_speed_fraction, "", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, max_floor_extension_s, "s", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, support_swing_speed_fraction, "", kWalk, 0, kInf, false),
      LOCOID_TUNING(foot_lock, support_speed_fraction, "", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, min_contact_s, "s", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, max_gap_s, "s", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, blend_s, "s", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, swing_lift, "", kWalk, 0, kInf, true),
      LOCOID_TUNING(foot_lock, toe_pivot, "", kWalk, 0, 1, true),
      LOCOID_TUNING(foot_lock, floor_percentile, "", kWalk, 0, 1, true),
      LOCOID_TUNING(foot_lock, yield_bisections, "halvings", kWalk, 0, 52, true),
  };
  return fields;
}

#undef LOCOID_TUNING

const TuningField* find_tuning_field(std::string_view name) {
  for (const TuningField& f : tuning_fields())
    if (f.name == name) return &f;
  return nullptr;
}

std::string tuning_error(const LocomotionTuning& tuning) {
  LocomotionTuning t = tuning;
  for (const TuningField& f : tuning_fields()) {
    const double v = f.value(t);
    const bool above_lo = f.lo_closed ? v >= f.lo : v > f.lo;
    if (!(std::isfinite(v) && above_lo && v <= f.hi))
      return "tuning " + std::string(f.name) + ": expected a value in " + range_text(f) + ", got " +
             number(v);
  }
  for (const Band& b : kBands) {
    const double lo = find_tuning_field(b.lo)->value(t), hi = find_tuning_field(b.hi)->value(t);
    if (!(lo < hi))
      return "tuning " + std::string(b.lo) + " and " + std::string(b.hi) +
             ": expected the first below the second, got " + number(lo) + " and " + number(hi);
  }
  return "";
}

void validate_tuning(const LocomotionTuning& tuning, const std::string& who) {
  const std::string error = tuning_error(tuning);
  if (!error.empty()) throw std::invalid_argument(who + ": " + error);
}

void apply_tuning(LocomotionTuning& tuning,
                  const std::vector<std::string>& settings,
                  bool walk_stage_only,
                  const std::string& who) {
  for (const std::string& s : settings) {
    const std::string head = who + ": --tune " + s + ": ";
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument(head + "expected NAME=VALUE, got no '=' (hint: e.g. --tune " +
                                  "foot_lock.contact_height_m=0.04; docs/locomotion.md lists the "
                                  "names)");
    const TuningField* f = find_tuning_field(s.substr(0, eq));
    if (f == nullptr)
      throw std::invalid_argument(head + "expected a tuning name, got '" + s.substr(0, eq) +
                                  "' (hint: docs/locomotion.md, \"Tuning\", lists the names)");
    if (walk_stage_only && f->stage == TuningStage::kLearn)
      throw std::invalid_argument(head + "expected a value walk can change, got one learn " +
                                  "used to make the model (hint: learn --tune " + s + ")");
    const std::string text = s.substr(eq + 1);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
      throw std::invalid_argument(head + "expected a number, got '" + text + "'");
    f->value(tuning) = v;
    const std::string error = tuning_error(tuning);
    if (!error.empty()) throw std::invalid_argument(head + error);
  }
}

}  // namespace locoid
