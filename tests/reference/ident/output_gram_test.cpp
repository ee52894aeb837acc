// The output regression's Gram, by the modal and the structured recursions, against the Gram of
// its folded rows.
#include "reference/ident/detail/output_gram.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "reference/ident/detail/least_squares.hpp"
#include "reference/ident/detail/output_regressor.hpp"
#include "reference/ident/input_matrices.hpp"

namespace locoid {
namespace {

// A random model with rho(A) = 0.9 (so A^t stays O(1) over the record) and random data.
struct RegressionCase {
  StateSpaceModel model;
  Experiment experiment;
};

RegressionCase random_case(
    Eigen::Index n, Eigen::Index m, Eigen::Index p, Eigen::Index N, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = normal(rng);
    return M;
  };
  Eigen::MatrixXd A = random(n, n);
  A *= 0.9 / A.eigenvalues().cwiseAbs().maxCoeff();
  return {{A, random(n, m), random(p, n), random(p, m)}, {random(m, N), random(p, N)}};
}

Eigen::MatrixXd folded_gram(const RegressionCase& c, detail::RegressorUnknowns unknowns) {
  const Eigen::Index q =
      detail::regressor_columns(c.model.states(), c.model.inputs(), c.model.outputs(), unknowns);
  detail::QrAccumulator acc(q);
  detail::fold_output_regression(c.model, c.experiment, unknowns, acc);
  return acc.r().transpose() * acc.r();
}

// Both sides sum O(N) products of O(1) terms in different orders: rounding of ~N eps relative to
// the Gram's largest entry, for the modal recursion (cond(V) <= 100) up to 3e-13 at N = 1000
// (modal_gram.hpp); 1e-11 leaves 30x over that and 75x over N eps at N <= 600.
constexpr double kRelativeTolerance = 1e-11;

Eigen::MatrixXd gram(const RegressionCase& c, detail::RegressorUnknowns unknowns, bool modal) {
  const MemorySource one({&c.experiment, 1});
  return detail::OutputRegressionGram(c.model, unknowns, modal)(one, 0, kDefaultChunkSamples);
}

// Both recursions (the modal one where the random A's eigenvectors allow it).
RC_GTEST_PROP(OutputGram, EqualsTheGramOfTheFoldedRows, ()) {
  const Eigen::Index n = *rc::gen::inRange(1, 7), m = *rc::gen::inRange(1, 4),
                     p = *rc::gen::inRange(1, 9);
  // Lengths around and across the chunk sizes (16, 256) and a single sample.
  const Eigen::Index N = *rc::gen::inRange(1, 600);
  const bool with_d = *rc::gen::arbitrary<bool>();
  const bool allow_modal = *rc::gen::arbitrary<bool>();
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  const auto unknowns =
      with_d ? detail::RegressorUnknowns::kX0BD : detail::RegressorUnknowns::kX0BNoFeedthrough;
  const RegressionCase c = random_case(n, m, p, N, seed);
  const Eigen::MatrixXd expected = folded_gram(c, unknowns);
  const Eigen::MatrixXd got = gram(c, unknowns, allow_modal);
  RC_TAG(detail::OutputRegressionGram(c.model, unknowns, allow_modal).modal() ? "modal"
                                                                              : "structured");
  RC_ASSERT(got.rows() == expected.rows());
  RC_ASSERT((got - expected).norm() <= kRelativeTolerance * expected.norm());
}

// A made non-normal by a random similarity T = I + scale (random strictly upper part), so that
// cond(V) spreads over 1 .. 1e3 and beyond: wherever the modal recursion is chosen (cond(V) <=
// 100) it must be as exact as on a normal A. (Beyond the bound the folded rows themselves lose
// digits to A^t's transient growth, so they are no reference there.) N = 1000 as in the SLICOT
// case's records.
RC_GTEST_PROP(OutputGram, ModalIsExactForNonNormalAUpToItsBound, ()) {
  const Eigen::Index n = *rc::gen::inRange(2, 13), m = *rc::gen::inRange(1, 4),
                     p = *rc::gen::inRange(1, 13);
  const double scale = *rc::gen::inRange(0, 12) / 10.0;
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  RegressionCase c = random_case(n, m, p, 1000, seed);
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  std::normal_distribution<double> normal;
  for (Eigen::Index j = 1; j < n; ++j)
    for (Eigen::Index i = 0; i < j; ++i) T(i, j) = scale * normal(rng);
  c.model.A = T * c.model.A * T.inverse();
  const auto unknowns = detail::RegressorUnknowns::kX0BD;
  const detail::OutputRegressionGram chosen(c.model, unknowns);
  const bool modal = chosen.modal() != nullptr;  // rapidcheck cannot show a null pointer
  RC_PRE(modal);
  RC_TAG(chosen.modal()->eigenvector_condition() < 10 ? "cond(V) < 10" : "cond(V) 10 .. 100");
  const Eigen::MatrixXd expected = folded_gram(c, unknowns);
  const MemorySource one({&c.experiment, 1});
  const Eigen::MatrixXd got = chosen(one, 0, kDefaultChunkSamples);
  // Measured up to 3e-13 at cond(V) = 100 (modal_gram.hpp); 1e-11 leaves 30x.
  RC_ASSERT((got - expected).norm() <= kRelativeTolerance * expected.norm());
}

TEST(OutputGram, ModalRecursionWhereTheEigenvectorsAreWellConditioned) {
  RegressionCase c = random_case(5, 2, 4, 300, 3);
  // A normal A (cond(V) = 1), with a complex pair: the modal recursion.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  A.topLeftCorner(2, 2) << 0.8, -0.3, 0.3, 0.8;
  A.diagonal().tail(3) << 0.5, -0.2, 0.95;
  c.model.A = A;
  const auto unknowns = detail::RegressorUnknowns::kX0BD;
  EXPECT_NE(detail::OutputRegressionGram(c.model, unknowns).modal(), nullptr);
  const Eigen::MatrixXd expected = folded_gram(c, unknowns);
  EXPECT_LE((gram(c, unknowns, true) - expected).norm(), kRelativeTolerance * expected.norm());
  // A Jordan block has no eigenvector basis: the structured recursion, just as exact.
  c.model.A.topLeftCorner(2, 2) << 0.8, 1.0, 0.0, 0.8;
  EXPECT_EQ(detail::OutputRegressionGram(c.model, unknowns).modal(), nullptr);
  const Eigen::MatrixXd jordan = folded_gram(c, unknowns);
  EXPECT_LE((gram(c, unknowns, true) - jordan).norm(), kRelativeTolerance * jordan.norm());
}

// Long records take lambda^t of fast modes below 1e-100, where the modal recursion flushes them
// to 0 (against subnormal slowdowns, which only the benchmarks can see): the Gram must stay
// exact across the flush.
TEST(OutputGram, ModalRecursionStaysExactWhereFastModesAreFlushed) {
  RegressionCase c = random_case(3, 1, 2, 5000, 4);
  c.model.A = Eigen::Vector3d(0.3, -0.25, 0.9).asDiagonal();
  const auto unknowns = detail::RegressorUnknowns::kX0BNoFeedthrough;
  ASSERT_NE(detail::OutputRegressionGram(c.model, unknowns).modal(), nullptr);
  const Eigen::MatrixXd expected = folded_gram(c, unknowns);
  // N = 5000: N eps = 1e-12 relative; 1e-10 leaves 100x for the order of the sums.
  EXPECT_LE((gram(c, unknowns, true) - expected).norm(), 1e-10 * expected.norm());
}

TEST(OutputGram, JointLeastSquaresIsTheSameOnTwoThreads) {
  std::vector<Experiment> experiments;
  const RegressionCase c = random_case(4, 2, 3, 300, 7);
  for (std::uint32_t j = 0; j < 5; ++j) {
    Experiment e = random_case(4, 2, 3, 100 + 37 * j, 100 + j).experiment;
    e.y = simulate(c.model, e.u, Eigen::VectorXd::Constant(4, 1.0 + j)) + 1e-2 * e.y;
    experiments.push_back(e);
  }
  const InputMatrices one = input_matrices_joint(c.model.A, c.model.C, experiments, true, 1);
  const InputMatrices two = input_matrices_joint(c.model.A, c.model.C, experiments, true, 2);
  // The same Gram matrices summed in the same order: identical to the last bit.
  EXPECT_EQ(one.B, two.B);
  EXPECT_EQ(one.D, two.D);
  ASSERT_EQ(one.x0.size(), two.x0.size());
  for (std::size_t j = 0; j < one.x0.size(); ++j) EXPECT_EQ(one.x0[j], two.x0[j]);
}

TEST(OutputGram, RejectsARegressionWithoutUnknownB) {
  const RegressionCase c = random_case(2, 1, 2, 20, 1);
  EXPECT_THROW(detail::OutputRegressionGram(c.model, detail::RegressorUnknowns::kX0),
               std::logic_error);
}

}  // namespace
}  // namespace locoid
