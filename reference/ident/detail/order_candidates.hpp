/// @file
/// Several orders identified on the same data and block rows (the validation rule's candidates):
/// identify's stages 1-2 (the R factor and the SVD of L32), which every order shares, run once;
/// stages 3-6 run per order, and the least-squares A alone (stage 3) is there to reject an order
/// before its B, D and x0 are estimated.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>

#include "reference/ident/identify.hpp"

namespace locoid::detail {

class OrderCandidates {
 public:
  /// Checks the data and options as identify() does (std::invalid_argument), then runs stages 1-2
  /// with s block rows. `experiments` are read again by identify(n): they must outlive this.
  OrderCandidates(std::span<const Experiment> experiments,
                  const IdentifyOptions& options,
                  Eigen::Index s);
  ~OrderCandidates();
  OrderCandidates(const OrderCandidates&) = delete;
  OrderCandidates& operator=(const OrderCandidates&) = delete;

  /// The singular values of L32; empty when stages 1-2 failed numerically.
  const Eigen::VectorXd& singular_values() const;
  /// The spectral radius of order n's least-squares A (stage 3, before any stability step);
  /// +inf where stages 1-3 failed numerically. 1 <= n < s. Stage 3 is kept for identify(n).
  double unconstrained_radius(Eigen::Index n);
  /// The same result as identify(experiments, options) with options.order = n,
  /// options.block_rows = s and options.stability = `stability`. 1 <= n < s.
  IdentifyResult identify(Eigen::Index n, StabilityMethod stability);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace locoid::detail
