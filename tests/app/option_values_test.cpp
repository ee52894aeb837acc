#include "app/option_values.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace locoid::app {
namespace {

TEST(ParseOrder, AcceptsAutoAndPositiveIntegers) {
  EXPECT_EQ(parse_order("auto", "--order"), 0);
  EXPECT_EQ(parse_order("1", "--order"), 1);
  EXPECT_EQ(parse_order("15", "--order"), 15);
}

TEST(ParseOrder, RejectsEverythingElseWithTheOptionName) {
  for (const char* bad : {"", "0", "-3", "abc", "3.5", "4x", " 4", "1e3", "auto "}) {
    try {
      parse_order(bad, "--order");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--order"), std::string::npos) << e.what();
    }
  }
}

TEST(PositiveCount, FailsAsTheSpelledCountDoes) {
  EXPECT_EQ(positive_count(7, "--order"), 7);
  for (long long bad : {0LL, -2LL}) {
    std::string as_number, as_text;
    try {
      positive_count(bad, "--order");
    } catch (const std::invalid_argument& e) {
      as_number = e.what();
    }
    try {
      parse_order(std::to_string(bad), "--order");
    } catch (const std::invalid_argument& e) {
      as_text = e.what();
    }
    EXPECT_FALSE(as_number.empty());
    EXPECT_EQ(as_number, as_text);  // a keyword's int and a flag's text fail alike
  }
}

TEST(FrameTimeOfRate, IsTheInverseOrZero) {
  EXPECT_DOUBLE_EQ(frame_time_of_rate(30, "--fps"), 1.0 / 30);
  EXPECT_EQ(frame_time_of_rate(0, "--fps"), 0.0);  // 0: the captures' own rate
  EXPECT_THROW(frame_time_of_rate(-1, "--fps"), std::invalid_argument);
  EXPECT_THROW(frame_time_of_rate(std::numeric_limits<double>::infinity(), "--fps"),
               std::invalid_argument);
}

TEST(ParseBlockRows, AcceptsAutoAndTwoOrMore) {
  EXPECT_EQ(parse_block_rows("auto", "--block-rows"), 0);
  EXPECT_EQ(parse_block_rows("2", "--block-rows"), 2);
  EXPECT_EQ(parse_block_rows("20", "--block-rows"), 20);
}

TEST(ParseBlockRows, RejectsOneAndEverythingElseWithTheOptionName) {
  for (const char* bad : {"1", "0", "-2", "", "two", "2.0"}) {
    try {
      parse_block_rows(bad, "--block-rows");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--block-rows"), std::string::npos) << e.what();
    }
  }
}

TEST(ParseChoices, RoundTripThroughTheirNames) {
  for (BdMethod m : {BdMethod::kJointLeastSquares, BdMethod::kEq11})
    EXPECT_EQ(parse_bd_method(to_string(m)), m);
  for (X0Method m : {X0Method::kLeastSquares, X0Method::kEq16})
    EXPECT_EQ(parse_x0_method(to_string(m)), m);
  for (OrderRule r : {OrderRule::kNoiseFloor, OrderRule::kLargestGap})
    EXPECT_EQ(parse_order_rule(to_string(r)), r);
  for (RFactorStrategy r : {RFactorStrategy::kDenseQr,
                            RFactorStrategy::kStream,
                            RFactorStrategy::kGram,
                            RFactorStrategy::kAuto})
    EXPECT_EQ(parse_rfactor(to_string(r)), r);
  for (StabilityMethod m : {StabilityMethod::kAuto,
                            StabilityMethod::kNone,
                            StabilityMethod::kLmi,
                            StabilityMethod::kConstraintGeneration,
                            StabilityMethod::kPad})
    EXPECT_EQ(parse_stability(to_string(m)), m);
  using synthetic::InputKind;
  for (InputKind k :
       {InputKind::kWhiteGaussian, InputKind::kPrbs, InputKind::kMultisine, InputKind::kLowPass})
    EXPECT_EQ(parse_input_kind(to_string(k)), k);
}

TEST(ParseChoices, RejectUnknownNames) {
  EXPECT_THROW(parse_bd_method("eq12"), std::invalid_argument);
  EXPECT_THROW(parse_x0_method(""), std::invalid_argument);
  EXPECT_THROW(parse_order_rule("gap"), std::invalid_argument);
  EXPECT_THROW(parse_rfactor("svd"), std::invalid_argument);
  EXPECT_THROW(parse_stability("lyapunov"), std::invalid_argument);
  EXPECT_THROW(parse_input_kind("pink"), std::invalid_argument);
}

}  // namespace
}  // namespace locoid::app
