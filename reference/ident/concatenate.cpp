#include "reference/ident/concatenate.hpp"

namespace locoid {

Experiment concatenate(std::span<const Experiment> experiments) {
  Eigen::Index total = 0;
  for (const Experiment& e : experiments) total += e.samples();
  const Eigen::Index m = experiments.empty() ? 0 : experiments.front().u.rows();
  const Eigen::Index p = experiments.empty() ? 0 : experiments.front().y.rows();
  Experiment all{Eigen::MatrixXd(m, total), Eigen::MatrixXd(p, total)};
  Eigen::Index at = 0;
  for (const Experiment& e : experiments) {
    all.u.middleCols(at, e.samples()) = e.u;
    all.y.middleCols(at, e.samples()) = e.y;
    at += e.samples();
  }
  return all;
}

}  // namespace locoid
