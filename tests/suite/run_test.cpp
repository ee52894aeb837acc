#include "suite/run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace locoid::suite {
namespace {

// Bad options fail at once, before any case runs or any file is written.
TEST(Run, ChecksItsOptionsFirst) {
  EXPECT_THROW(run({.no_data = true, .impl_timeout = 0}), std::invalid_argument);
  EXPECT_THROW(run({.cases = "no-such-case/*", .no_data = true, .list = true}),
               std::invalid_argument);
  EXPECT_THROW(run({.impls = {"mine=x {dataset} {model}", "mine=y {dataset} {model}"},
                    .no_data = true,
                    .list = true}),
               std::invalid_argument);
  EXPECT_THROW(run({.data = "/no/such/folder", .list = true}), std::runtime_error);
}

TEST(Run, ListsTheSelectedCasesAndPasses) {
  testing::internal::CaptureStdout();
  const SuiteRunResult result = run({.cases = "exactness/*", .no_data = true, .list = true});
  const std::string listed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(result.verdict, SuiteVerdict::kPassed);
  EXPECT_EQ(result.message, "");
  EXPECT_EQ(std::count(listed.begin(), listed.end(), '\n'), 7) << listed;
  EXPECT_EQ(listed.rfind("exactness/n1-m1-p1  [quick]  ", 0), 0u) << listed;
}

}  // namespace
}  // namespace locoid::suite
