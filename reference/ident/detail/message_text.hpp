/// @file
/// Numbers in messages: three significant digits in %g style, so that 3.2e-15 does not print as
/// std::to_string's "0.000000" and 1.004 does not lose the digits that matter.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace locoid::detail {

/// `value` as printf's %.3g: 3.2e-15, 1.09, 1e+12, inf, nan.
inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

/// A spectral radius: 4 significant digits, and more wherever fewer would print a radius beside
/// 1 as 1 itself (1.00049 as 1.0005, never 1), so that "rho(A) = ... > 1" always reads true.
inline std::string rho_text(double rho) {
  char text[40];
  for (int digits = 4; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, rho);
    const double shown = std::strtod(text, nullptr);
    if ((shown < 1) == (rho < 1) && (shown > 1) == (rho > 1)) break;
  }
  return text;
}

}  // namespace locoid::detail
