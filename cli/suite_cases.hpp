/// @file
/// The built-in battery of `locoid suite` (embedded defaults, fixed seeds): exactness on
/// noise-free data, consistency under noise, multi-dataset against concatenation, order
/// selection, feedthrough off, and the B/D and x0 method variants.
#pragma once

#include <vector>

#include "cli/suite_case.hpp"

namespace locoid::cli {

/// Every built-in case, in a fixed order; the ones marked quick form `locoid suite --quick`.
std::vector<SuiteCase> builtin_cases();

}  // namespace locoid::cli
