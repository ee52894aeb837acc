#include "peers/slicot/slicot_identify.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <stdexcept>

#include "metrics/model_scores.hpp"
#include "reference/ident/initial_state.hpp"
#include "reference/io/daisy.hpp"
#include "synthetic/random_system.hpp"

namespace locoid {
namespace {

/// Noise-free experiments of unequal length from one seeded random system.
struct Exact {
  StateSpaceModel truth;
  std::vector<Experiment> experiments;
};

Exact exact_problem(std::uint64_t seed, Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  synthetic::SystemSpec system;
  system.n = n;
  system.m = m;
  system.p = p;
  synthetic::ExperimentSpec spec;
  spec.experiments = 3;
  spec.samples_min = 300;
  spec.samples_max = 600;
  synthetic::SyntheticData data = synthetic::random_problem(seed, system, spec);
  return {std::move(data.truth), std::move(data.experiments)};
}

// The bar: SLICOT and the reference agree to 1e-8 on noise-free data, compared through
// the Markov parameters (similarity invariant). Both are exact to ~1e-14 here; 1e-8 leaves the
// margin that conditioning (cond(T) = 10, poles up to 0.95) may take on other machines.
constexpr double kAgreement = 1e-8;

class SlicotAgreesWithReference
    : public ::testing::TestWithParam<std::tuple<Eigen::Index, Eigen::Index, Eigen::Index>> {};

TEST_P(SlicotAgreesWithReference, OnNoiseFreeData) {
  const auto [n, m, p] = GetParam();
  const Exact e = exact_problem(100 + static_cast<std::uint64_t>(n * 100 + m * 10 + p), n, m, p);
  IdentifyOptions options;
  options.order = n;
  const IdentifyResult ours = identify(e.experiments, options);
  const IdentifyResult theirs = slicot::slicot_identify(e.experiments, n, 0);
  EXPECT_EQ(theirs.order, n);
  EXPECT_EQ(theirs.block_rows, ours.block_rows);
  EXPECT_LT(metrics::markov_rel_error(ours.model, theirs.model), kAgreement);
  EXPECT_LT(metrics::markov_rel_error(e.truth, theirs.model), kAgreement);
  // IB01CD's x0 reproduce every record: the fit is exact up to rounding.
  ASSERT_EQ(theirs.x0.size(), e.experiments.size());
  EXPECT_GT(metrics::simulation_fit(theirs.model, e.experiments, theirs.x0).fit_percent_min,
            99.9999);
  // The singular values of the same R factor (same s) agree, relative to the largest.
  ASSERT_EQ(theirs.singular_values.size(), ours.singular_values.size());
  EXPECT_LT((theirs.singular_values - ours.singular_values).cwiseAbs().maxCoeff(),
            1e-10 * ours.singular_values(0));
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         SlicotAgreesWithReference,
                         ::testing::Values(std::make_tuple(1, 1, 1),
                                           std::make_tuple(4, 2, 3),
                                           std::make_tuple(6, 1, 1),
                                           std::make_tuple(3, 4, 1),
                                           std::make_tuple(8, 2, 2),
                                           std::make_tuple(10, 3, 24)));

TEST(SlicotIdentify, EstimatesTheOrderOfExactDataByTheLargestGap) {
  const Exact e = exact_problem(7, 5, 2, 3);
  const IdentifyResult theirs = slicot::slicot_identify(e.experiments, 0, 12);
  EXPECT_EQ(theirs.order, 5);
  EXPECT_LT(metrics::markov_rel_error(e.truth, theirs.model), kAgreement);
}

TEST(SlicotIdentify, OutputOnlyRecords) {
  std::mt19937_64 rng(3);
  synthetic::ExperimentSpec spec;
  spec.experiments = 2;
  spec.samples_min = spec.samples_max = 800;
  const synthetic::SyntheticData data =
      synthetic::sinusoid_experiments(rng, {0.3, 1.1}, {1.0, 0.998}, 2, spec);
  const IdentifyResult theirs = slicot::slicot_identify(data.experiments, 4, 8);
  // Eigenvalues on or next to the unit circle, well separated: rounding error only.
  EXPECT_LT(metrics::eig_match_error(data.truth, theirs.model), 1e-8);
  ASSERT_EQ(theirs.x0.size(), 2u);
  EXPECT_GT(metrics::simulation_fit(theirs.model, data.experiments, theirs.x0).fit_percent_min,
            99.9999);
}

TEST(SlicotIdentify, FailuresThrowWithAClearMessageInsteadOfStopping) {
  const Exact e = exact_problem(9, 4, 2, 3);
  // n >= s is rejected before SLICOT is called.
  try {
    slicot::slicot_identify(e.experiments, 6, 5);
    FAIL() << "n >= s was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("0 <= n < s"), std::string::npos) << error.what();
  }
  // Records shorter than 2s: IB01AD's own check comes back as INFO < 0 through our xerbla_,
  // and the process goes on.
  std::vector<Experiment> short_records = e.experiments;
  short_records[1].u.conservativeResize(Eigen::NoChange, 20);
  short_records[1].y.conservativeResize(Eigen::NoChange, 20);
  try {
    slicot::slicot_identify(short_records, 4, 20);
    FAIL() << "a record of 20 samples with s = 20 was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("IB01AD returned INFO = -"), std::string::npos)
        << error.what();
  }
}

// The CD player arm: SLICOT's singular values on the same data as the published deck (s = 15);
// with ALG = Q here against the published ALG = C, agreement is limited by the Cholesky path's
// squared condition number (tests/reference/ident/daisy_cd_player_test.cpp: up to 8e-8).
TEST(SlicotIdentify, DaisyCdPlayerSingularValuesMatchThePublishedOnes) {
  const std::filesystem::path data = LOCOID_DATA_DIR "/daisy";
  if (!std::filesystem::exists(data / "CD_player_arm.dat"))
    GTEST_SKIP() << "DaISy data not found under " << data << " (tests/CMakeLists.txt)";
  const Eigen::MatrixXd table = io::read_numeric_table(data / "CD_player_arm.dat");
  const std::vector<Experiment> record{
      {table.leftCols(2).transpose(), table.rightCols(2).transpose()}};
  const IdentifyResult theirs = slicot::slicot_identify(record, 8, 15);
  const Eigen::VectorXd published = io::read_diary_matrix(
      data / "reference_results/slicot_ib01_octave-forge/CD_player_arm_dat_order.dia", "sval");
  ASSERT_EQ(theirs.singular_values.size(), published.size());
  EXPECT_LT((theirs.singular_values - published).cwiseQuotient(published).cwiseAbs().maxCoeff(),
            1e-6);
  // Measured, not judged here (the suite's daisy/cd-player-arm case judges the fit): the
  // simulation fit of SLICOT's METH = M model is far below the reference's 75 %, and is the
  // same with IB01CD's x0 and with least-squares x0, so it comes from IB01BD's B and D.
  const double fit_ib01cd_x0 =
      metrics::simulation_fit(theirs.model, record, theirs.x0).fit_percent_mean;
  const std::vector<Eigen::VectorXd> ls_x0{initial_state_least_squares(theirs.model, record[0]).x0};
  const double fit_ls_x0 = metrics::simulation_fit(theirs.model, record, ls_x0).fit_percent_mean;
  RecordProperty("fit_ib01cd_x0", std::to_string(fit_ib01cd_x0));
  RecordProperty("fit_least_squares_x0", std::to_string(fit_ls_x0));
}

}  // namespace
}  // namespace locoid
