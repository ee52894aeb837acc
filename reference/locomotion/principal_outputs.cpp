#include "reference/locomotion/principal_outputs.hpp"

#include <Eigen/Eigenvalues>
#include <cassert>

namespace locoid {

PrincipalOutputs principal_outputs(const std::vector<Experiment>& experiments, Eigen::Index count) {
  const Eigen::Index p = experiments.front().y.rows();
  assert(count >= 1 && count <= p);
  PrincipalOutputs principal;
  principal.mean = Eigen::VectorXd::Zero(p);
  double samples = 0;
  for (const Experiment& e : experiments) {
    principal.mean += e.y.rowwise().sum();
    samples += static_cast<double>(e.samples());
  }
  principal.mean /= samples;
  Eigen::MatrixXd scatter = Eigen::MatrixXd::Zero(p, p);
  for (const Experiment& e : experiments) {
    const Eigen::MatrixXd centred = e.y.colwise() - principal.mean;
    scatter.selfadjointView<Eigen::Lower>().rankUpdate(centred);
  }
  // Eigen's eigenvalues come in increasing order: the leading directions are the last columns.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(
      scatter.selfadjointView<Eigen::Lower>());
  principal.basis = eigen.eigenvectors().rightCols(count).rowwise().reverse();
  return principal;
}

std::vector<Experiment> project_outputs(const std::vector<Experiment>& experiments,
                                        const PrincipalOutputs& principal) {
  std::vector<Experiment> projected;
  projected.reserve(experiments.size());
  for (const Experiment& e : experiments)
    projected.push_back({e.u, principal.basis.transpose() * (e.y.colwise() - principal.mean)});
  return projected;
}

void expand_outputs(StateSpaceModel& model,
                    OperatingPoint& operating_point,
                    const PrincipalOutputs& principal) {
  model.C = principal.basis * model.C;
  model.D = principal.basis * model.D;
  operating_point.y_mean = principal.mean + principal.basis * operating_point.y_mean;
}

}  // namespace locoid
