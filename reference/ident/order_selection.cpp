#include "reference/ident/order_selection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace locoid {
namespace {

// Singular values below this fraction of sigma_1 are at rounding level for data of order 1..1e4
// samples (eps * sqrt(K) * cond stays far below it); a noisy record never gets there.
constexpr double kExactRankRelative = 1e-9;
// A cliff of 4 decades separates exact-rank singular values from rounding noise; noisy data show
// gaps of one decade at most.
constexpr double kExactRankGap = 1e4;

// SLICOT IB01OD with TOL < 0, step for step: n = s to start with (0 when sigma_1 = 0); over the
// first s values only, n = the i with the largest log10(sigma_i / sigma_{i+1}) > 0 (the first of
// equal gaps); an exact zero sigma_{i+1} ends the scan, and gives n = i if no gap was positive.
Eigen::Index largest_gap(const Eigen::Ref<const Eigen::VectorXd>& sigma, Eigen::Index s) {
  if (sigma(0) == 0) return 0;
  const Eigen::Index scanned = std::min(s, sigma.size());
  Eigen::Index n = s;
  double gap = 0;
  for (Eigen::Index i = 1; i < scanned; ++i) {  // the gap after the i-th value (1-based)
    if (sigma(i) == 0) {
      if (gap == 0) n = i;
      break;
    }
    const double log_gap = std::log10(sigma(i - 1)) - std::log10(sigma(i));
    if (log_gap > gap) {
      gap = log_gap;
      n = i;
    }
  }
  return n;
}

Eigen::Index exact_rank(const Eigen::Ref<const Eigen::VectorXd>& sigma) {
  for (Eigen::Index i = 0; i + 1 < sigma.size(); ++i) {
    const bool at_rounding_level = sigma(i + 1) < kExactRankRelative * sigma(0);
    const bool cliff = sigma(i) > kExactRankGap * sigma(i + 1);
    if (at_rounding_level && cliff) return i + 1;
  }
  return 0;
}

// Gavish-Donoho optimal hard threshold tau = omega(beta) median(sigma) (their eq. 5).
double gavish_donoho_threshold(const Eigen::Ref<const Eigen::VectorXd>& sigma,
                               Eigen::Index rows,
                               Eigen::Index cols) {
  const double beta = static_cast<double>(std::min(rows, cols)) / std::max(rows, cols);
  const double omega = 0.56 * beta * beta * beta - 0.95 * beta * beta + 1.82 * beta + 1.43;
  std::vector<double> sorted(sigma.data(), sigma.data() + sigma.size());
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  return omega * *mid;
}

// Scanning up from the median, the first step sigma_i / sigma_{i+1} > 1 + 8 a^{-2/3} above tau
// ends the noise bulk. Inside a Marchenko-Pastur bulk of a values the relative spacing near the
// edge is O(a^{-2/3}); 8 times it is a jump the bulk itself does not make.
Eigen::Index bulk_edge(const Eigen::Ref<const Eigen::VectorXd>& sigma, double tau) {
  const Eigen::Index a = sigma.size();
  const double jump = 1.0 + 8.0 * std::pow(static_cast<double>(a), -2.0 / 3.0);
  for (Eigen::Index i = a / 2 - 1; i >= 0; --i)
    if (sigma(i) > tau && sigma(i) > jump * sigma(i + 1)) return i + 1;
  return (sigma.array() > tau).count();
}

}  // namespace

Eigen::Index choose_order(const Eigen::Ref<const Eigen::VectorXd>& sigma,
                          Eigen::Index rows,
                          Eigen::Index cols,
                          Eigen::Index max_order,
                          OrderRule rule) {
  if (sigma.size() == 0 || max_order < 1) return 1;
  Eigen::Index n = 0;
  switch (rule) {
    case OrderRule::kLargestGap:
      n = largest_gap(sigma, max_order + 1);
      break;
    case OrderRule::kNoiseFloor:
      n = exact_rank(sigma);
      if (n == 0) n = bulk_edge(sigma, gavish_donoho_threshold(sigma, rows, cols));
      break;
    case OrderRule::kValidation:
      throw std::logic_error("choose_order: the validation rule needs the data (identify runs it)");
  }
  return std::clamp<Eigen::Index>(n, 1, max_order);
}

}  // namespace locoid
