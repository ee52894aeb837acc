/// @file
/// Choosing the model order n from the singular values of L32 (docs/identification.md).
#pragma once

#include <Eigen/Core>

#include "reference/ident/identify.hpp"

namespace locoid {

/// The order chosen by `rule` from sigma (decreasing), the singular values of the rows x cols
/// matrix L32 (rows = s p, cols = s (m + p)), with max_order = s - 1 (identify's bound n < s).
/// The result is clamped to [1, max_order].
///
/// kNoiseFloor:
///  1. Exact data: if some sigma_{i+1} < 1e-9 sigma_1 follows a gap sigma_i / sigma_{i+1} > 1e4,
///     the numerical rank i is the order (noise-free data leave a cliff at rounding level).
///  2. Otherwise the noise floor: the median of sigma estimates it, and the Gavish-Donoho (2014)
///     threshold tau = omega(beta) median(sigma), beta = min/max aspect ratio,
///     omega(beta) ~= 0.56 beta^3 - 0.95 beta^2 + 1.82 beta + 1.43 (their eq. 5), bounds the
///     noise bulk from below. Scanning up from the median, the first relative jump
///     sigma_i / sigma_{i+1} > 1 + 8 a^{-2/3} (a = number of singular values) at a sigma_i > tau
///     ends the bulk: n = i. Without such a jump n = #{sigma > tau}. Heteroscedastic output noise
///     stretches the bulk above tau, which the jump test tolerates and the bare threshold does not.
///     The median must lie in the bulk, so the rule needs n < min(rows, cols) / 2.
/// kLargestGap: SLICOT IB01OD (called by IB01AD) with TOL < 0, exactly: over the first s =
/// max_order
///     + 1 values only, n = argmax_{i < s} log10(sigma_i / sigma_{i+1}) among positive gaps (the
///     first of equal ones); an exact zero sigma_{i+1} ends the scan (n = i if no gap was
///     positive); no positive gap leaves SLICOT's n = s, clamped here to s - 1 (IB01BD needs n < s
///     as well).
/// kValidation is not a rule on sigma (order_validation.hpp): std::logic_error.
Eigen::Index choose_order(const Eigen::Ref<const Eigen::VectorXd>& sigma,
                          Eigen::Index rows,
                          Eigen::Index cols,
                          Eigen::Index max_order,
                          OrderRule rule);

}  // namespace locoid
