#include "reference/ident/hankel.hpp"

namespace locoid {

Eigen::Index hankel_columns(Eigen::Index samples, Eigen::Index s) {
  return samples >= 2 * s ? samples - 2 * s + 1 : 0;
}

Eigen::MatrixXd stacked_hankel_transposed(std::span<const Experiment> experiments, Eigen::Index s) {
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  Eigen::Index K = 0;
  for (const Experiment& e : experiments) K += hankel_columns(e.samples(), s);
  // Column offsets of the four block rows U_f, U_p, Y_p, Y_f in H^T.
  const Eigen::Index uf = 0, up = s * m, yp = 2 * s * m, yf = 2 * s * m + s * p;
  Eigen::MatrixXd Ht(K, 2 * s * (m + p));
  Eigen::Index row = 0;
  for (const Experiment& e : experiments) {
    const Eigen::Index Kj = hankel_columns(e.samples(), s);
    // Block row i of U_p holds u(k + i) for k = 0..Kj-1: a transposed slice of u.
    for (Eigen::Index i = 0; i < s; ++i) {
      Ht.block(row, up + i * m, Kj, m) = e.u.middleCols(i, Kj).transpose();
      Ht.block(row, uf + i * m, Kj, m) = e.u.middleCols(s + i, Kj).transpose();
      Ht.block(row, yp + i * p, Kj, p) = e.y.middleCols(i, Kj).transpose();
      Ht.block(row, yf + i * p, Kj, p) = e.y.middleCols(s + i, Kj).transpose();
    }
    row += Kj;
  }
  return Ht;
}

}  // namespace locoid
