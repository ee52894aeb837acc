#include "metrics/detail/assignment.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace locoid::metrics::detail {
namespace {

/// Kuhn's augmenting path from `row`; col_owner[c] is the row holding column c, or -1.
bool augment(const Eigen::Ref<const Eigen::MatrixXd>& cost,
             double threshold,
             Eigen::Index row,
             std::vector<char>& visited,
             std::vector<Eigen::Index>& col_owner) {
  for (Eigen::Index c = 0; c < cost.cols(); ++c) {
    const auto uc = static_cast<std::size_t>(c);
    if (cost(row, c) > threshold || visited[uc]) continue;
    visited[uc] = 1;
    if (col_owner[uc] < 0 || augment(cost, threshold, col_owner[uc], visited, col_owner)) {
      col_owner[uc] = row;
      return true;
    }
  }
  return false;
}

/// A perfect matching of the rows among entries <= threshold, as col_owner, or empty if none.
std::vector<Eigen::Index> match_rows(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                                     double threshold) {
  std::vector<Eigen::Index> col_owner(static_cast<std::size_t>(cost.cols()), -1);
  std::vector<char> visited(static_cast<std::size_t>(cost.cols()));
  for (Eigen::Index r = 0; r < cost.rows(); ++r) {
    std::fill(visited.begin(), visited.end(), 0);
    if (!augment(cost, threshold, r, visited, col_owner)) return {};
  }
  return col_owner;
}

}  // namespace

double bottleneck_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                             std::vector<Eigen::Index>* match) {
  if (cost.rows() > cost.cols())
    throw std::invalid_argument("bottleneck_assignment: expected rows <= cols, got " +
                                std::to_string(cost.rows()) + " x " + std::to_string(cost.cols()) +
                                " (hint: pass the smaller set as rows)");
  if (!cost.allFinite() || (cost.size() > 0 && cost.minCoeff() < 0))
    throw std::invalid_argument("bottleneck_assignment: expected finite costs >= 0");
  if (match) match->assign(static_cast<std::size_t>(cost.rows()), -1);
  if (cost.rows() == 0) return 0.0;
  std::vector<double> levels;
  levels.reserve(static_cast<std::size_t>(cost.size()));
  for (Eigen::Index c = 0; c < cost.cols(); ++c)
    for (Eigen::Index r = 0; r < cost.rows(); ++r) levels.push_back(cost(r, c));
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  // The largest level always admits a perfect matching (rows <= cols, complete bipartite graph).
  std::size_t lo = 0, hi = levels.size() - 1;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (match_rows(cost, levels[mid]).empty())
      lo = mid + 1;
    else
      hi = mid;
  }
  if (match) {
    const std::vector<Eigen::Index> col_owner = match_rows(cost, levels[lo]);
    for (std::size_t c = 0; c < col_owner.size(); ++c)
      if (col_owner[c] >= 0)
        (*match)[static_cast<std::size_t>(col_owner[c])] = static_cast<Eigen::Index>(c);
  }
  return levels[lo];
}

}  // namespace locoid::metrics::detail
