#include "reference/ident/hankel_gram.hpp"

#include <vector>

#include "reference/ident/hankel.hpp"

namespace locoid {
namespace {

// Lagged correlations of one experiment in (offset, channel) order: index o * q + c, q = m + p.
void add_lagged_correlations(const Experiment& e, Eigen::Index s, Eigen::MatrixXd& S) {
  const Eigen::Index m = e.u.rows(), q = m + e.y.rows(), K = hankel_columns(e.samples(), s);
  Eigen::MatrixXd z(q, e.samples());
  z << e.u, e.y;
  const Eigen::Index offsets = 2 * s;
  for (Eigen::Index d = 0; d < offsets; ++d) {
    Eigen::MatrixXd block = z.middleCols(0, K) * z.middleCols(d, K).transpose();  // o1 = 0
    for (Eigen::Index o1 = 0; o1 + d < offsets; ++o1) {
      if (o1 > 0) {
        // Slide the window by one sample: drop k = o1 - 1, add k = o1 - 1 + K.
        block.noalias() -= z.col(o1 - 1) * z.col(o1 - 1 + d).transpose();
        block.noalias() += z.col(o1 - 1 + K) * z.col(o1 - 1 + d + K).transpose();
      }
      S.block(o1 * q, (o1 + d) * q, q, q) += block;
      if (d > 0) S.block((o1 + d) * q, o1 * q, q, q) += block.transpose();
    }
  }
}

}  // namespace

Eigen::MatrixXd hankel_gram(std::span<const Experiment> experiments, Eigen::Index s) {
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  const Eigen::Index q = m + p, r = 2 * s * q;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(r, r);
  for (const Experiment& e : experiments) add_lagged_correlations(e, s, S);
  // H's row order: U_f (u at offsets s..2s-1), U_p (u at 0..s-1), Y_p (y at 0..s-1), Y_f (y at
  // s..2s-1); row h of H is row source[h] of S.
  std::vector<Eigen::Index> source;
  source.reserve(static_cast<std::size_t>(r));
  const auto add_block =
      [&](Eigen::Index first_offset, Eigen::Index first_channel, Eigen::Index channels) {
        for (Eigen::Index o = first_offset; o < first_offset + s; ++o)
          for (Eigen::Index c = 0; c < channels; ++c) source.push_back(o * q + first_channel + c);
      };
  add_block(s, 0, m);
  add_block(0, 0, m);
  add_block(0, m, p);
  add_block(s, m, p);
  Eigen::MatrixXd G(r, r);
  for (Eigen::Index j = 0; j < r; ++j)
    for (Eigen::Index i = 0; i < r; ++i)
      G(i, j) = S(source[static_cast<std::size_t>(i)], source[static_cast<std::size_t>(j)]);
  return G;
}

}  // namespace locoid
