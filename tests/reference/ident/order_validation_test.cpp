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
  EXPECT_EQ(v.order, 4) << "held-out fits: " << v.fit.transpose();
  // Too small an order leaves a mode unexplained: clearly worse than the best.
  EXPECT_LT(v.fit(2), v.fit.maxCoeff() - kValidationTolerance);
  // The rule's definition: the chosen order is within the tolerance of the best, none smaller is.
  EXPECT_GE(v.fit(v.order - 1), v.fit.maxCoeff() - kValidationTolerance);
}

TEST(OrderValidation, OneRecordIsSplitAtTwoThirds) {
  const testing::Case c = testing::make_case(32, 3, 1, 2, 1, 1500, 30.0);
  const OrderValidation v = validate_orders(c.data.experiments, validation_rule(6));
  EXPECT_EQ(v.order, 3) << "held-out fits: " << v.fit.transpose();
  EXPECT_GT(v.fit(2), 90.0);  // 30 dB output noise leaves ~3 % of each channel unexplained
}

TEST(OrderValidation, IdentifyUsesTheChosenOrderAndKeepsTheFits) {
  const testing::Case c = testing::make_case(33, 4, 2, 3, 4, 600, 30.0);
  const IdentifyResult r = identify(c.data.experiments, validation_rule(8));
  const OrderValidation v = validate_orders(c.data.experiments, validation_rule(8));
  EXPECT_EQ(r.order, v.order);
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
  EXPECT_EQ(v.order, 3) << "held-out fits: " << v.fit.transpose();
  EXPECT_GT(v.fit(2), 90.0);
}

TEST(OrderValidation, TooShortAHeldOutPartIsADataError) {
  const testing::Case c = testing::make_case(35, 2, 1, 1, 1, 300);
  const Experiment& record = c.data.experiments.front();
  const std::vector<Experiment> short_record{{record.u.leftCols(45), record.y.leftCols(45)}};
  try {
    validate_orders(short_record, validation_rule(10));  // held out: 15 < 2 s samples
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("held-out part"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace locoid
