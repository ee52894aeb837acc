// Principal outputs (reference/locomotion/principal_outputs.hpp): a model identified on the
// leading principal components of its outputs, expanded back to every output, is the model of
// the full outputs wherever they lie in the kept directions.
#include "reference/locomotion/principal_outputs.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "reference/ident/identify.hpp"
#include "reference/locomotion/cascade.hpp"

namespace locoid {
namespace {

// Rounding of sums over a few thousand samples of unit-size values.
constexpr double kRoundingTol = 1e-10;

// Outputs y = mean + M z of rank k (M: p x k), z a random walk of a stable 2-state system driven
// by a random input: a few experiments of `samples` each.
std::vector<Experiment> low_rank_experiments(Eigen::Index p, Eigen::Index k, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index r, Eigen::Index c) {
    return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); }).eval();
  };
  const Eigen::MatrixXd M = random(p, k);
  const Eigen::VectorXd mean = random(p, 1);
  Eigen::Matrix2d A;
  A << 0.9, 0.3, -0.3, 0.9;
  const Eigen::MatrixXd B = random(2, 2), C = random(k, 2), D = random(k, 2);
  std::vector<Experiment> experiments;
  for (int j = 0; j < 3; ++j) {
    Experiment e{random(2, 400), Eigen::MatrixXd(p, 400)};
    Eigen::Vector2d x = random(2, 1);
    for (Eigen::Index t = 0; t < 400; ++t) {
      e.y.col(t) = mean + M * (C * x + D * e.u.col(t));
      x = A * x + B * e.u.col(t);
    }
    experiments.push_back(std::move(e));
  }
  return experiments;
}

TEST(PrincipalOutputs, TheBasisIsOrthonormalAndKeepsOutputsOfItsRank) {
  const std::vector<Experiment> experiments = low_rank_experiments(9, 3, 1);
  const PrincipalOutputs principal = principal_outputs(experiments, 3);
  ASSERT_EQ(principal.basis.rows(), 9);
  ASSERT_EQ(principal.basis.cols(), 3);
  EXPECT_TRUE((principal.basis.transpose() * principal.basis)
                  .isApprox(Eigen::Matrix3d::Identity(), kRoundingTol));
  const std::vector<Experiment> projected = project_outputs(experiments, principal);
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    ASSERT_EQ(projected[j].y.rows(), 3);
    EXPECT_EQ(projected[j].u, experiments[j].u);
    const Eigen::MatrixXd back = (principal.basis * projected[j].y).colwise() + principal.mean;
    EXPECT_LT((back - experiments[j].y).norm(), kRoundingTol * experiments[j].y.norm()) << j;
  }
  // Largest variance first.
  const Eigen::VectorXd variance = projected[0].y.rowwise().squaredNorm();
  EXPECT_GE(variance(0), variance(1));
  EXPECT_GE(variance(1), variance(2));
}

TEST(PrincipalOutputs, TheExpandedModelPredictsTheFullOutputs) {
  const std::vector<Experiment> experiments = low_rank_experiments(12, 3, 2);
  const PrincipalOutputs principal = principal_outputs(experiments, 3);
  IdentifyOptions o;
  o.order = 2;
  o.block_rows = 6;
  o.remove_operating_point = true;
  IdentifyResult r = identify(project_outputs(experiments, principal), o);
  expand_outputs(r.model, r.operating_point, principal);
  ASSERT_EQ(r.model.outputs(), 12);
  ASSERT_EQ(r.operating_point.y_mean.size(), 12);
  // Outputs in the kept directions: the expanded model predicts what the model of the full
  // outputs predicts (the same observability range, and least squares whose residual outside the
  // kept directions is zero), up to the rounding of two identifications.
  const IdentifyResult full = identify(experiments, o);
  const auto sub_model = [](const IdentifyResult& i) {
    SubModel m;
    m.model = i.model;
    m.operating_point = i.operating_point;
    return m;
  };
  for (std::size_t j = 0; j < experiments.size(); ++j) {
    const Eigen::MatrixXd expanded = simulate_sub_model(sub_model(r), experiments[j].u, r.x0[j]);
    const Eigen::MatrixXd direct =
        simulate_sub_model(sub_model(full), experiments[j].u, full.x0[j]);
    EXPECT_LT((expanded - direct).norm(), 1e-8 * direct.norm()) << j;
  }
}

}  // namespace
}  // namespace locoid
