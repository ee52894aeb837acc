#include "app/suite.hpp"

namespace locoid::app {

const char* SuiteResult::status() const {
  switch (verdict) {
    case suite::SuiteVerdict::kPassed:
      return "passed";
    case suite::SuiteVerdict::kFailed:
      return "failed";
    case suite::SuiteVerdict::kInternalError:
      return "internal_error";
  }
  return "internal_error";
}

SuiteResult run_suite(const SuiteRequest& request) {
  const suite::SuiteRunResult r = suite::run(request.options);
  return {r.verdict, r.message};
}

}  // namespace locoid::app
