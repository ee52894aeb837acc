/// @file
/// Numbers in messages: three significant digits in %g style, so that 3.2e-15 does not print as
/// std::to_string's "0.000000" and 1.004 does not lose the digits that matter.
#pragma once

#include <cstdio>
#include <string>

namespace locoid::detail {

/// `value` as printf's %.3g: 3.2e-15, 1.09, 1e+12, inf, nan.
inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace locoid::detail
