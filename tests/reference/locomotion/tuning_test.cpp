// Every tuning value in one recorded struct (reference/locomotion/tuning.hpp).
#include "reference/locomotion/tuning.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace locoid {
namespace {

TEST(Tuning, TheDefaultsAreValidAndEveryFieldIsNamedOnce) {
  EXPECT_EQ(tuning_error(LocomotionTuning{}), "");
  std::set<std::string_view> names;
  for (const TuningField& f : tuning_fields()) EXPECT_TRUE(names.insert(f.name).second) << f.name;
  // Each name reaches its own member: writing through one changes only that value.
  for (const TuningField& f : tuning_fields()) {
    LocomotionTuning t;
    f.value(t) += 1;
    int changed = 0;
    LocomotionTuning defaults;
    for (const TuningField& g : tuning_fields()) changed += g.value(t) != g.value(defaults);
    EXPECT_EQ(changed, 1) << f.name;
  }
}

TEST(Tuning, AValueOutOfItsRangeIsNamedWithTheRange) {
  LocomotionTuning t;
  t.foot_lock.contact_height_m = -0.01;
  EXPECT_NE(tuning_error(t).find("foot_lock.contact_height_m"), std::string::npos);
  EXPECT_NE(tuning_error(t).find("(0, inf) m"), std::string::npos) << tuning_error(t);
  t = {};
  t.gait.state_memory_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(tuning_error(t).find("gait.state_memory_s"), std::string::npos);
  t = {};
  t.oscillator.trial_ratio_min = 1.5;  // above trial_ratio_max
  EXPECT_NE(tuning_error(t).find("expected the first below the second"), std::string::npos);
  EXPECT_THROW(validate_tuning(t, "learn"), std::invalid_argument);
}

TEST(Tuning, SettingsApplyByNameAndRefuseWhatDoesNotFit) {
  LocomotionTuning t;
  apply_tuning(t, {"foot_lock.swing_lift=0.5", "turn.min_explained=0.4"}, false, "learn");
  EXPECT_DOUBLE_EQ(t.foot_lock.swing_lift, 0.5);
  EXPECT_DOUBLE_EQ(t.turn.min_explained, 0.4);
  const auto refuses = [](const std::string& setting, bool walk, const std::string& what) {
    LocomotionTuning u;
    try {
      apply_tuning(u, {setting}, walk, "walk");
      ADD_FAILURE() << "accepted " << setting;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("walk: --tune " + setting, 0), 0u) << e.what();
    }
  };
  refuses("foot_lock.contact_height_m", true, "expected NAME=VALUE");
  refuses("no_such.value=1", true, "expected a tuning name");
  refuses("foot_lock.blend_s=fast", true, "expected a number");
  refuses("foot_lock.blend_s=0.1x", true, "expected a number");
  refuses("turn.balance=0.3", true, "learn --tune");  // made the model: walk cannot change it
  refuses("foot_lock.toe_pivot=2", true, "[0, 1]");
}

}  // namespace
}  // namespace locoid
