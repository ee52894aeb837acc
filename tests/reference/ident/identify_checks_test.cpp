// Every precondition of identify() has its own exact error.
#include <gtest/gtest.h>

#include <limits>

#include "reference/ident/identify.hpp"

namespace locoid {
namespace {

std::vector<Experiment> records(int count, Eigen::Index m, Eigen::Index p, Eigen::Index N) {
  std::vector<Experiment> out;
  for (int j = 0; j < count; ++j) {
    Eigen::MatrixXd u(m, N), y(p, N);
    for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = std::sin(0.7 * i + j);
    for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = std::cos(1.3 * i + j);
    out.push_back({u, y});
  }
  return out;
}

void expect_error(const std::vector<Experiment>& data,
                  const IdentifyOptions& options,
                  const std::string& expected) {
  try {
    identify(data, options);
    FAIL() << "expected std::invalid_argument: " << expected;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

IdentifyOptions with(Eigen::Index n, Eigen::Index s) {
  IdentifyOptions o;
  o.order = n;
  o.block_rows = s;
  return o;
}

TEST(IdentifyChecks, NoExperiments) {
  expect_error({}, {}, "identify: no experiments given (hint: pass at least one record)");
}

TEST(IdentifyChecks, OutputCountMismatch) {
  auto data = records(2, 1, 2, 100);
  data[1].y = Eigen::MatrixXd::Ones(3, 100);
  expect_error(data,
               with(2, 4),
               "identify: experiment 1: expected 2 outputs (as experiment 0), got 3 (hint: y is p "
               "x N, one column per sample)");
}

TEST(IdentifyChecks, InputCountMismatch) {
  auto data = records(2, 2, 1, 100);
  data[1].u = Eigen::MatrixXd::Ones(1, 100);
  expect_error(data,
               with(2, 4),
               "identify: experiment 1: expected 2 inputs (as experiment 0), got 1 (hint: u is m x "
               "N, one column per sample)");
}

TEST(IdentifyChecks, SampleCountMismatch) {
  auto data = records(1, 1, 1, 100);
  data[0].u = Eigen::MatrixXd::Ones(1, 99);
  expect_error(data,
               with(2, 4),
               "identify: experiment 0: expected as many u samples as y samples (100), got 99 "
               "(hint: u and y need one column per sample each)");
}

TEST(IdentifyChecks, NaNAndInf) {
  auto data = records(2, 1, 1, 100);
  data[1].y(0, 5) = std::numeric_limits<double>::quiet_NaN();
  expect_error(data, with(2, 4), "identify: experiment 1: y contains NaN or Inf");
  data[1].y(0, 5) = 0;
  data[0].u(0, 7) = std::numeric_limits<double>::infinity();
  expect_error(data, with(2, 4), "identify: experiment 0: u contains NaN or Inf");
}

TEST(IdentifyChecks, OutputOnlyRejectsEq11) {
  auto data = records(2, 0, 2, 100);
  IdentifyOptions options = with(2, 4);
  options.bd = BdMethod::kEq11;
  expect_error(data,
               options,
               "identify: B/D method eq11 needs inputs, got m = 0 (hint: an output-only model has "
               "no B or D; use the default --bd ls)");
}

TEST(IdentifyChecks, OutputOnlyIsAccepted) {
  const IdentifyResult r = identify(records(2, 0, 2, 100), with(2, 4));
  EXPECT_EQ(r.model.inputs(), 0);
  EXPECT_EQ(r.model.D.rows(), 2);
}

TEST(IdentifyChecks, StabilityMarginOutOfRange) {
  IdentifyOptions options = with(2, 4);
  options.stability_margin = 1;
  expect_error(records(2, 1, 1, 100),
               options,
               "identify: expected a stability margin in [0, 1), got 1 (hint: rho(A) <= 1 "
               "- margin)");
}

TEST(IdentifyChecks, ThreadsOutOfRange) {
  IdentifyOptions options = with(2, 4);
  options.threads = 0;
  expect_error(
      records(2, 1, 1, 100),
      options,
      "identify: expected threads in [1, 256], got 0 (hint: at most one per core pays off)");
}

TEST(IdentifyChecks, OrderMustBeBelowBlockRows) {
  expect_error(records(2, 1, 1, 100),
               with(4, 4),
               "identify: order n = 4 needs n < s, got block rows s = 4 (hint: use at least 5 "
               "block rows)");
}

TEST(IdentifyChecks, TooFewBlockRows) {
  expect_error(records(2, 1, 1, 100),
               with(0, 1),
               "identify: expected block rows s >= 2 (or 0 = automatic), got 1 (hint: s = 2 is "
               "the smallest Hankel matrix with a past and a future)");
}

TEST(IdentifyChecks, NegativeBlockRows) {
  expect_error(records(2, 1, 1, 100),
               with(0, -3),
               "identify: expected block rows s >= 2 (or 0 = automatic), got -3 (hint: s = 2 is "
               "the smallest Hankel matrix with a past and a future)");
}

// The validation rule loops over n = 1 .. s - 1 before the dimensions are checked: s = 1 once
// reached an empty fit vector's maxCoeff (a segmentation fault from the command line).
TEST(IdentifyChecks, TooFewBlockRowsWithTheValidationRule) {
  for (const Eigen::Index s : {Eigen::Index{1}, Eigen::Index{-1}}) {
    IdentifyOptions options = with(0, s);
    options.order_rule = OrderRule::kValidation;
    expect_error(records(2, 1, 1, 100),
                 options,
                 "identify: expected block rows s >= 2 (or 0 = automatic), got " +
                     std::to_string(s) +
                     " (hint: s = 2 is the smallest Hankel matrix with a past and a future)");
  }
}

TEST(IdentifyChecks, OptionValuesAreCheckedBeforeTheData) {
  IdentifyOptions options = with(0, 1);
  options.order_rule = OrderRule::kValidation;
  expect_error({},
               options,
               "identify: expected block rows s >= 2 (or 0 = automatic), got 1 (hint: s = 2 is "
               "the smallest Hankel matrix with a past and a future)");
}

TEST(IdentifyChecks, ExperimentShorterThanTwoS) {
  auto data = records(3, 1, 1, 100);
  data[2] = records(1, 1, 1, 15)[0];
  expect_error(data,
               with(2, 8),
               "identify: experiment 2: expected at least 2s = 16 samples, got 15 (hint: fewer "
               "block rows, or drop the short record)");
}

TEST(IdentifyChecks, TooFewHankelColumns) {
  // 2 records of 20 samples with s = 5: K = 2 * 11 = 22 < 2s(m+p) = 30.
  expect_error(records(2, 2, 1, 20),
               with(2, 5),
               "identify: expected at least 2s(m+p) = 30 Hankel columns in total, got K = 22 "
               "(hint: more or longer experiments, or fewer block rows)");
}

}  // namespace
}  // namespace locoid
