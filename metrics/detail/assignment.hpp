/// @file
/// Bottleneck assignment (internal to locoid::metrics).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace locoid::metrics::detail {

/// Matches every row of the rows x cols cost matrix (rows <= cols, entries finite and >= 0) to
/// its own column so that the largest cost used is as small as possible, and returns that cost
/// (0 for rows = 0). `match`, if given, receives the column chosen for each row.
///
/// Method: binary search over the sorted distinct costs; at each threshold, Kuhn's augmenting
/// paths decide whether a perfect matching of the rows exists among the entries <= threshold.
/// O(rows^2 cols log(rows cols)); about a millisecond at rows = cols = 40. This minimises the
/// maximum, which is the quantity eig_match_error reports; the Hungarian algorithm minimises the
/// sum instead and can leave a larger maximum.
double bottleneck_assignment(const Eigen::Ref<const Eigen::MatrixXd>& cost,
                             std::vector<Eigen::Index>* match = nullptr);

}  // namespace locoid::metrics::detail
