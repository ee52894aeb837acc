// --order-rule validation: the order chosen by held-out simulation fit.
#include "reference/ident/order_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "reference/ident/identify.hpp"
#include "tests/reference/ident/test_systems.hpp"

namespace locoid {
namespace {

IdentifyOptions validation_rule(Eigen::Index s) {
  IdentifyOptions options;
  options.order_rule = OrderRule::kValidation;
  options.block_rows = s;
  return options;
}

TEST(OrderValidation, LeaveOneOutFindsTheTrueOrderAtThirtyDecibels) {
  const testing::Case c = testing::make_case(31, 4, 2, 3, 4, 600, 30.0);
  const OrderValidation v = validate_orders(c.data.experiments, validation_rule(8));
  ASSERT_EQ(v.fit.size(), 7);
  EXPECT_EQ(v.block_rows, 8);
  EXPECT_TRUE(v.fallback.empty()) << v.fallback;
  // Too small an order leaves a mode unexplained: clearly worse than the best.
  EXPECT_LT(v.fit(2), v.fit.maxCoeff() - kValidationTolerance);
  const IdentifyResult r = identify(c.data.experiments, validation_rule(8));
  EXPECT_EQ(r.order, 4) << "held-out fits: " << v.fit.transpose();
  EXPECT_GE(v.fit(r.order - 1), v.fit.maxCoeff() - kValidationTolerance);
}

TEST(OrderValidation, OneRecordGivesTwoFolds) {
  const testing::Case c = testing::make_case(32, 3, 1, 2, 1, 1500, 30.0);
  const OrderValidation v = validate_orders(c.data.experiments, validation_rule(6));
  const IdentifyResult r = identify(c.data.experiments, validation_rule(6));
  EXPECT_EQ(r.order, 3) << "held-out fits: " << v.fit.transpose();
  EXPECT_GT(v.fit(2), 90.0);  // 30 dB output noise leaves ~3 % of each channel unexplained
}

// The default rule already finds the true order at 30 dB: no order beats it by more than a point
// on every fold, so the rule keeps it (order 0 = the default rule's).
TEST(OrderValidation, KeepsTheDefaultOrderUnlessAnotherBeatsItOnEveryFold) {
  const testing::Case c = testing::make_case(31, 4, 2, 3, 4, 600, 30.0);
  IdentifyOptions noise_floor;
  noise_floor.block_rows = 8;
  ASSERT_EQ(identify(c.data.experiments, noise_floor).order, 4);
  EXPECT_EQ(validate_orders(c.data.experiments, validation_rule(8)).order, 0);
}

TEST(OrderValidation, IdentifyUsesTheChosenOrderAndKeepsTheFits) {
  const testing::Case c = testing::make_case(33, 4, 2, 3, 4, 600, 30.0);
  const IdentifyResult r = identify(c.data.experiments, validation_rule(8));
  const OrderValidation v = validate_orders(c.data.experiments, validation_rule(8));
  if (v.order > 0) {
    EXPECT_EQ(r.order, v.order);
  }
  EXPECT_EQ(r.block_rows, 8);
  ASSERT_EQ(r.validation_fit.size(), v.fit.size());
  EXPECT_EQ(r.validation_fit, v.fit);  // deterministic
}

TEST(OrderValidation, OperatingPointIsRemovedFromTheHeldOutPartToo) {
  testing::Case c = testing::make_case(34, 3, 1, 2, 3, 600, 30.0);
  for (Experiment& e : c.data.experiments) e.y.array() += 50.0;  // a large output offset
  IdentifyOptions options = validation_rule(6);
  options.remove_operating_point = true;
  const OrderValidation v = validate_orders(c.data.experiments, options);
  EXPECT_EQ(identify(c.data.experiments, options).order, 3)
      << "held-out fits: " << v.fit.transpose();
  EXPECT_GT(v.fit(2), 90.0);
}

// Below the rule's minimum record length the default rule decides, with one warning and no
// hint that cannot be followed (once: "fewer block rows" at s = 2).
TEST(OrderValidation, TooShortARecordFallsBackToTheDefaultRuleWithAWarning) {
  const testing::Case c = testing::make_case(35, 2, 1, 1, 1, 300);
  const Experiment& record = c.data.experiments.front();
  const std::vector<Experiment> short_record{{record.u.leftCols(45), record.y.leftCols(45)}};
  const OrderValidation v = validate_orders(short_record, validation_rule(10));
  EXPECT_EQ(v.order, 0);
  EXPECT_NE(v.fallback.find("held-out part"), std::string::npos) << v.fallback;
  IdentifyOptions options = validation_rule(0);
  const std::vector<Experiment> tiny{{record.u.leftCols(11), record.y.leftCols(11)}};
  const IdentifyResult r = identify(tiny, options);  // s = 2 fits 11 samples, a held-out 3 not
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings.front().find("order rule validation"), std::string::npos)
      << r.warnings.front();
  EXPECT_EQ(r.warnings.front().find("hint"), std::string::npos) << r.warnings.front();
}

}  // namespace
}  // namespace locoid
