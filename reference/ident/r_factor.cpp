#include "reference/ident/r_factor.hpp"

#include <stdexcept>

#include "reference/ident/hankel.hpp"
#include "reference/ident/lapack.hpp"
#include "reference/ident/stopwatch.hpp"

namespace locoid {
namespace {

// The factor is unique up to the signs of L's columns; make the diagonal non-negative so that
// every strategy returns the same matrix.
void normalize_signs(Eigen::MatrixXd& L) {
  for (Eigen::Index j = 0; j < L.cols(); ++j)
    if (L(j, j) < 0) L.col(j) = -L.col(j);
}

}  // namespace

RFactor r_factor(std::span<const Experiment> experiments,
                 Eigen::Index s,
                 RFactorStrategy strategy) {
  RFactor out;
  out.used = strategy;
  detail::Stopwatch clock;
  switch (strategy) {
    case RFactorStrategy::kDenseQr: {
      Eigen::MatrixXd Ht = stacked_hankel_transposed(experiments, s);
      out.hankel_seconds = clock.lap();
      // H = L Q^T  <=>  H^T = Q R with L = R^T (dgeqrf on the tall K x r form).
      out.L = detail::qr_r(Ht).transpose();
      normalize_signs(out.L);
      out.factor_seconds = clock.lap();
      return out;
    }
  }
  throw std::logic_error("r_factor: unknown strategy (bug in locoid)");
}

const char* to_string(RFactorStrategy strategy) {
  switch (strategy) {
    case RFactorStrategy::kDenseQr:
      return "qr";
  }
  return "unknown";
}

}  // namespace locoid
