#include "peers/slicot/slicot_identify.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "metrics/model_scores.hpp"
#include "reference/ident/order_selection.hpp"
#include "reference/io/daisy.hpp"
#include "synthetic/random_system.hpp"
#include "tests/data_dir.hpp"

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

using slicot::SlicotMethod;
// SLICOT's published settings (IB01BD METH = C): the suite's `slicot`.
constexpr SlicotMethod kPublished = SlicotMethod::kCombined;
constexpr SlicotMethod kMethods[] = {
    SlicotMethod::kCombined, SlicotMethod::kMoesp, SlicotMethod::kN4sid};

using Shape = std::tuple<Eigen::Index, Eigen::Index, Eigen::Index>;  // n, m, p
class SlicotAgreesWithReference : public ::testing::TestWithParam<std::tuple<Shape, SlicotMethod>> {
};

TEST_P(SlicotAgreesWithReference, OnNoiseFreeData) {
  const auto [shape, method] = GetParam();
  const auto [n, m, p] = shape;
  const Exact e = exact_problem(100 + static_cast<std::uint64_t>(n * 100 + m * 10 + p), n, m, p);
  IdentifyOptions options;
  options.order = n;
  const IdentifyResult ours = identify(e.experiments, options);
  const IdentifyResult theirs = slicot::slicot_identify(e.experiments, n, 0, method);
  EXPECT_EQ(theirs.order, n);
  EXPECT_EQ(theirs.block_rows, ours.block_rows);
  EXPECT_LT(metrics::markov_rel_error(ours.model, theirs.model), kAgreement);
  EXPECT_LT(metrics::markov_rel_error(e.truth, theirs.model), kAgreement);
  // IB01CD's x0 reproduce every record: the fit is exact up to rounding.
  ASSERT_EQ(theirs.x0.size(), e.experiments.size());
  EXPECT_GT(metrics::simulation_fit(theirs.model, e.experiments, theirs.x0).fit_percent_min,
            99.9999);
  // The singular values of the same R factor (same s) agree, relative to the largest (for
  // METH = N too: SLICOT's N4SID weighting makes its oblique projection's singular values those
  // of the MOESP block).
  ASSERT_EQ(theirs.singular_values.size(), ours.singular_values.size());
  EXPECT_LT((theirs.singular_values - ours.singular_values).cwiseAbs().maxCoeff(),
            1e-10 * ours.singular_values(0));
}

std::string shape_and_method_name(
    const ::testing::TestParamInfo<std::tuple<Shape, SlicotMethod>>& info) {
  const auto [shape, method] = info.param;
  const auto [n, m, p] = shape;
  // A stream, not operator+: GCC 12's -Wrestrict misfires on this std::string concatenation.
  std::ostringstream name;
  name << 'n' << n << "_m" << m << "_p" << p << "_meth_" << to_string(method);
  return name.str();
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         SlicotAgreesWithReference,
                         ::testing::Combine(::testing::Values(Shape{1, 1, 1},
                                                              Shape{4, 2, 3},
                                                              Shape{6, 1, 1},
                                                              Shape{3, 4, 1},
                                                              Shape{8, 2, 2},
                                                              Shape{10, 3, 24}),
                                            ::testing::ValuesIn(kMethods)),
                         shape_and_method_name);

TEST(SlicotIdentify, EstimatesTheOrderOfExactDataByTheLargestGap) {
  const Exact e = exact_problem(7, 5, 2, 3);
  const IdentifyResult theirs = slicot::slicot_identify(e.experiments, 0, 12, kPublished);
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
  for (SlicotMethod method : kMethods) {
    const IdentifyResult theirs = slicot::slicot_identify(data.experiments, 4, 8, method);
    // Eigenvalues on or next to the unit circle, well separated: rounding error only.
    EXPECT_LT(metrics::eig_match_error(data.truth, theirs.model), 1e-8) << to_string(method);
    ASSERT_EQ(theirs.x0.size(), 2u);
    EXPECT_GT(metrics::simulation_fit(theirs.model, data.experiments, theirs.x0).fit_percent_min,
              99.9999)
        << to_string(method);
  }
}

TEST(SlicotIdentify, FailuresThrowWithAClearMessageInsteadOfStopping) {
  const Exact e = exact_problem(9, 4, 2, 3);
  // n >= s is rejected before SLICOT is called.
  try {
    slicot::slicot_identify(e.experiments, 6, 5, kPublished);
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
    slicot::slicot_identify(short_records, 4, 20, kPublished);
    FAIL() << "a record of 20 samples with s = 20 was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("IB01AD returned INFO = -"), std::string::npos)
        << error.what();
  }
}

// --order-rule largest-gap is IB01OD's rule (TOL < 0), checked two ways: applied to SLICOT's own
// singular values it gives SLICOT's order exactly (the rule, free of any rounding difference
// between the two R factors), and locoid's identify with the rule picks the same n as SLICOT on
// the same data and s (end to end; ALG = Q against locoid's R factor changes the values by
// rounding only, and no gap here is that close to another).
void expect_largest_gap_as_slicot(const std::vector<Experiment>& data,
                                  Eigen::Index s,
                                  const std::string& what) {
  const IdentifyResult theirs = slicot::slicot_identify(data, 0, s, kPublished);
  const Eigen::Index m = data.front().u.rows(), p = data.front().y.rows();
  EXPECT_EQ(choose_order(theirs.singular_values, s * p, s * (m + p), s - 1, OrderRule::kLargestGap),
            theirs.order)
      << what << ": SLICOT's singular values " << theirs.singular_values.head(s).transpose();
  IdentifyOptions options;
  options.block_rows = s;
  options.order_rule = OrderRule::kLargestGap;
  options.stability = StabilityMethod::kNone;  // the order does not depend on it
  EXPECT_EQ(identify(data, options).order, theirs.order) << what;
}

TEST(SlicotLargestGap, SameOrderOnRandomNoisySystems) {
  std::mt19937_64 rng(28);
  for (int trial = 0; trial < 24; ++trial) {
    synthetic::SystemSpec system;
    system.n = std::uniform_int_distribution<Eigen::Index>(1, 8)(rng);
    system.m = std::uniform_int_distribution<Eigen::Index>(1, 3)(rng);
    system.p = std::uniform_int_distribution<Eigen::Index>(1, 3)(rng);
    synthetic::ExperimentSpec spec;
    spec.experiments = std::uniform_int_distribution<Eigen::Index>(1, 3)(rng);
    spec.samples_min = 300;
    spec.samples_max = 1200;
    spec.snr_db = std::uniform_real_distribution<double>(5, 60)(rng);
    const Eigen::Index s = std::uniform_int_distribution<Eigen::Index>(system.n + 1, 15)(rng);
    const synthetic::SyntheticData d = synthetic::random_problem(rng(), system, spec);
    std::ostringstream what;
    what << "trial " << trial << " (n " << system.n << ", m " << system.m << ", p " << system.p
         << ", " << spec.snr_db << " dB, s " << s << ")";
    expect_largest_gap_as_slicot(d.experiments, s, what.str());
  }
}

// The five DaISy records at SLICOT's deck s (CD player 15, power plant 10) and at s = 20, 10, 5:
// where the old rule scanned all s p values it picked 19 on records SLICOT gives 2 or 6.
TEST(SlicotLargestGap, SameOrderOnTheDaisyRecords) {
  const std::filesystem::path dir = LOCOID_DATA_DIR "/daisy";
  if (!std::filesystem::exists(dir / "dryer.dat"))
    GTEST_SKIP() << "DaISy data not found under " << dir << " (tests/CMakeLists.txt)";
  struct Record {
    const char* file;
    Eigen::Index first_input, inputs, first_output, outputs;
    std::vector<Eigen::Index> block_rows;
  };
  const Record records[] = {{"CD_player_arm.dat", 0, 2, 2, 2, {15, 20, 10, 5}},
                            {"powerplant.dat", 1, 5, 6, 3, {10, 5, 3}},
                            {"ballbeam.dat", 0, 1, 1, 1, {20, 10, 5}},
                            {"dryer.dat", 0, 1, 1, 1, {20, 10, 5}},
                            {"exchanger.dat", 1, 1, 2, 1, {20, 10, 5}}};
  for (const Record& r : records) {
    const Eigen::MatrixXd table = io::read_numeric_table(dir / r.file);
    const std::vector<Experiment> data{{table.middleCols(r.first_input, r.inputs).transpose(),
                                        table.middleCols(r.first_output, r.outputs).transpose()}};
    for (const Eigen::Index s : r.block_rows)
      expect_largest_gap_as_slicot(data, s, std::string(r.file) + " at s " + std::to_string(s));
  }
}

class SlicotCdPlayer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kData / "CD_player_arm.dat"))
      GTEST_SKIP() << "DaISy data not found under " << kData << " (tests/CMakeLists.txt)";
    const Eigen::MatrixXd table = io::read_numeric_table(kData / "CD_player_arm.dat");
    record_ = {{table.leftCols(2).transpose(), table.rightCols(2).transpose()}};
  }
  const std::filesystem::path kData = locoid::test::data_dir() / "daisy";
  const std::filesystem::path kPublishedDir = kData / "reference_results/slicot_ib01_octave-forge";
  std::vector<Experiment> record_;
};

// SLICOT's singular values on the same data as the published deck (s = 15); with ALG = Q here
// against the published ALG = C, agreement is limited by the Cholesky path's squared condition
// number (tests/reference/ident/daisy_cd_player_test.cpp: up to 8e-8).
TEST_F(SlicotCdPlayer, SingularValuesMatchThePublishedOnes) {
  const IdentifyResult theirs = slicot::slicot_identify(record_, 8, 15, kPublished);
  const Eigen::VectorXd published =
      io::read_diary_matrix(kPublishedDir / "CD_player_arm_dat_order.dia", "sval");
  ASSERT_EQ(theirs.singular_values.size(), published.size());
  EXPECT_LT((theirs.singular_values - published).cwiseQuotient(published).cwiseAbs().maxCoeff(),
            1e-6);
}

// The published settings reproduce SLICOT's published model (sident.dia, x0 from findBD.dia),
// compared through the project's simulation fit and the Markov parameters. ALG = Q against the
// published ALG = C changes the singular values by up to 8e-8 relative: measured Markov
// difference 7.5e-9 and equal fits to 6 digits; 1e-6 and 0.01 points leave margins and still
// reject METH = M's B, D (Markov difference 33, fit -15 500 %).
TEST_F(SlicotCdPlayer, PublishedSettingsReproduceThePublishedModel) {
  const std::filesystem::path sident = kPublishedDir / "CD_player_arm_dat_sident.dia";
  const StateSpaceModel published{io::read_diary_matrix(sident, "A"),
                                  io::read_diary_matrix(sident, "B"),
                                  io::read_diary_matrix(sident, "C"),
                                  io::read_diary_matrix(sident, "D")};
  const std::vector<Eigen::VectorXd> published_x0{
      io::read_diary_matrix(kPublishedDir / "CD_player_arm_dat_findBD.dia", "x0")};
  const double published_fit =
      metrics::simulation_fit(published, record_, published_x0).fit_percent_mean;
  RecordProperty("fit_published", std::to_string(published_fit));
  for (SlicotMethod method : kMethods) {
    const IdentifyResult theirs = slicot::slicot_identify(record_, 8, 15, method);
    const double fit = metrics::simulation_fit(theirs.model, record_, theirs.x0).fit_percent_mean;
    RecordProperty(std::string("fit_meth_") + to_string(method), std::to_string(fit));
    if (method != kPublished) continue;
    EXPECT_LT(metrics::markov_rel_error(published, theirs.model), 1e-6);
    EXPECT_NEAR(fit, published_fit, 0.01);
  }
}

}  // namespace
}  // namespace locoid
