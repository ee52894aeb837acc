#include "reference/ident/hankel.hpp"

#include "reference/ident/detail/huge_pages.hpp"

namespace locoid {

Eigen::Index hankel_columns(Eigen::Index samples, Eigen::Index s) {
  return samples >= 2 * s ? samples - 2 * s + 1 : 0;
}

void hankel_rows_transposed(const Experiment& experiment,
                            Eigen::Index s,
                            Eigen::Index first,
                            Eigen::Ref<Eigen::MatrixXd> out) {
  const Eigen::Index m = experiment.u.rows(), p = experiment.y.rows(), count = out.rows();
  // Column offsets of the four block rows U_f, U_p, Y_p, Y_f in H^T.
  const Eigen::Index uf = 0, up = s * m, yp = 2 * s * m, yf = 2 * s * m + s * p;
  // Block row i of U_p holds u(k + i) for the windows k: a transposed slice of u.
  for (Eigen::Index i = 0; i < s; ++i) {
    out.middleCols(up + i * m, m) = experiment.u.middleCols(first + i, count).transpose();
    out.middleCols(uf + i * m, m) = experiment.u.middleCols(first + s + i, count).transpose();
    out.middleCols(yp + i * p, p) = experiment.y.middleCols(first + i, count).transpose();
    out.middleCols(yf + i * p, p) = experiment.y.middleCols(first + s + i, count).transpose();
  }
}

Eigen::MatrixXd stacked_hankel_transposed(std::span<const Experiment> experiments, Eigen::Index s) {
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  Eigen::Index K = 0;
  for (const Experiment& e : experiments) K += hankel_columns(e.samples(), s);
  Eigen::MatrixXd Ht = detail::huge_page_matrix(K, 2 * s * (m + p));
  Eigen::Index row = 0;
  for (const Experiment& e : experiments) {
    const Eigen::Index Kj = hankel_columns(e.samples(), s);
    hankel_rows_transposed(e, s, 0, Ht.middleRows(row, Kj));
    row += Kj;
  }
  return Ht;
}

}  // namespace locoid
