// Where a walk's feet are in contact (reference/locomotion/contacts.hpp), on hand-made toe tracks.
#include "reference/locomotion/contacts.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace locoid {
namespace {

constexpr double kDt = 1.0 / 30.0;

// A toe planted at x0 for `stance` frames, then swinging forward at `swing_speed` m/s, `height`
// m above the floor (0).
std::vector<Eigen::Vector3d> toe_track(int stance, int swing, double swing_speed, double height) {
  std::vector<Eigen::Vector3d> toe;
  for (int t = 0; t < stance; ++t) toe.emplace_back(0.0, 0.0, 0.0);
  for (int t = 1; t <= swing; ++t) toe.emplace_back(0.0, height, swing_speed * kDt * t);
  return toe;
}

TEST(Contacts, APlantedToeIsInContactAndASwingingOneIsNot) {
  const FootLockTuning o;
  const FootTrack f = foot_track(toe_track(10, 10, 3.0, 0.2), kDt, 0.0, 1.2, o);
  EXPECT_TRUE(f.contact[3]);
  EXPECT_TRUE(f.on_floor[3]);
  EXPECT_DOUBLE_EQ(f.speed[3], 0);
  EXPECT_FALSE(f.contact[15]);  // 20 cm up at 3 m/s
  EXPECT_NEAR(f.speed[15], 3.0, 1e-12);
}

TEST(Contacts, RunsFillShortGapsDropShortContactsAndExtendOnTheFloor) {
  FootLockTuning o;  // min contact 0.15 s (5 frames at 30 fps), gaps under 0.1 s (3) filled
  FootTrack f;
  const std::vector<int> pattern = {1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0};
  for (int c : pattern) {
    f.toe.emplace_back(0, 0, 0);
    f.speed.push_back(0);
    f.contact.push_back(c == 1);
    f.on_floor.push_back(false);
  }
  f.on_floor[10] = f.on_floor[11] = true;  // the toe stays on the floor two frames longer
  const std::vector<ContactRun> runs = contact_runs(f, kDt, o);
  ASSERT_EQ(runs.size(), 1u);  // 0..9 after the 2-frame gap is filled; 15..16 is too short
  EXPECT_EQ(runs[0].core_begin, 0);
  EXPECT_EQ(runs[0].core_end, 10);
  EXPECT_EQ(runs[0].end, 12);
}

TEST(Contacts, WithNoFootInContactTheSlowerLowFootSupports) {
  const FootLockTuning o;
  std::array<FootTrack, 2> feet;
  feet[0] = foot_track(toe_track(0, 8, 1.0, 0.02), kDt, 0.0, 1.2, o);  // sliding, low
  feet[1] = foot_track(toe_track(0, 8, 3.0, 0.15), kDt, 0.0, 1.2, o);  // swinging
  ASSERT_FALSE(feet[0].contact[4]);  // 1 m/s is above 0.6 x 1.2 m/s
  add_support_contacts(feet, 0.0, 1.2, o);
  EXPECT_TRUE(feet[0].contact[4]);
  EXPECT_FALSE(feet[1].contact[4]);
}

}  // namespace
}  // namespace locoid
