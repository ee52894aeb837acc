// DaISy CD-player arm against SLICOT's published IB01AD/IB01BD/IB01CD results
// (../shared/data/daisy; ../shared/data/PROVENANCE.md). Skipped when the data folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "metrics/model_scores.hpp"
#include "reference/ident/identify.hpp"
#include "reference/ident/initial_state.hpp"
#include "reference/io/daisy.hpp"
#include "tests/data_dir.hpp"

namespace locoid {
namespace {

const std::filesystem::path kData = locoid::test::data_dir() / "daisy";
const std::filesystem::path kSlicot = kData / "reference_results/slicot_ib01_octave-forge";

class DaisyCdPlayer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kData / "CD_player_arm.dat"))
      GTEST_SKIP() << "DaISy data not found under " << kData
                   << " (scripts/fetch_data.sh, docs/data.md)";
    const Eigen::MatrixXd table = io::read_numeric_table(kData / "CD_player_arm.dat");
    ASSERT_EQ(table.cols(), 4);
    // Columns 1-2: inputs, 3-4: outputs (../shared/data/PROVENANCE.md); one row per sample.
    experiment_.u = table.leftCols(2).transpose();
    experiment_.y = table.rightCols(2).transpose();
  }
  Experiment experiment_;
};

// SLICOT's deck: s = 15, METH = M (MOESP with past inputs and outputs = PO-MOESP). Normalization:
// none is needed. IB01AD factors the unscaled block-Hankel matrix (one row per window, N - 2s + 1
// rows), and the singular values of the MOESP block are invariant to the order of the rows within
// the past block [U_p; Y_p] and to the signs of the factor, which are all that differ from ours.
TEST_F(DaisyCdPlayer, SingularValuesMatchSlicots) {
  IdentifyOptions options;
  options.block_rows = 15;
  options.order = 8;
  const std::vector<Experiment> data{experiment_};
  const IdentifyResult r = identify(data, options);
  const Eigen::VectorXd slicot =
      io::read_diary_matrix(kSlicot / "CD_player_arm_dat_order.dia", "sval");
  ASSERT_EQ(r.singular_values.size(), slicot.size());
  const Eigen::VectorXd& ours = r.singular_values;
  // SLICOT's deck uses its Cholesky path (ALG = C): the Gram matrix squares the condition number
  // of H (sigma_1 / sigma_30 ~ 1e3 here), so its small singular values carry errors of about
  // eps cond(H)^2 sigma_1 / sigma_i; the observed worst agreement is 8e-8. 1e-6 keeps a margin and
  // still rejects any wrong scaling or block order, which change the values by O(1).
  EXPECT_LT((ours - slicot).cwiseQuotient(slicot).cwiseAbs().maxCoeff(), 1e-6)
      << "ours: " << ours.transpose() << "\nslicot: " << slicot.transpose();
}

TEST_F(DaisyCdPlayer, FitOfOrderEightIsWithinOnePointOfSlicots) {
  const std::vector<Experiment> data{experiment_};
  IdentifyOptions options;
  options.block_rows = 15;
  options.order = 8;
  const IdentifyResult r = identify(data, options);
  const auto sident = kSlicot / "CD_player_arm_dat_sident.dia";
  StateSpaceModel slicot{io::read_diary_matrix(sident, "A"),
                         io::read_diary_matrix(sident, "B"),
                         io::read_diary_matrix(sident, "C"),
                         io::read_diary_matrix(sident, "D")};
  const Eigen::VectorXd slicot_x0 =
      io::read_diary_matrix(kSlicot / "CD_player_arm_dat_findBD.dia", "x0");
  const std::vector<Eigen::VectorXd> slicot_x0s{slicot_x0};
  const metrics::FitScores ours = metrics::simulation_fit(r.model, data, r.x0);
  const metrics::FitScores theirs = metrics::simulation_fit(slicot, data, slicot_x0s);
  RecordProperty("fit_reference", std::to_string(ours.fit_percent_mean));
  RecordProperty("fit_slicot", std::to_string(theirs.fit_percent_mean));
  EXPECT_GT(ours.fit_percent_mean, theirs.fit_percent_mean - 1.0)
      << "ours " << ours.fit_percent_mean << " slicot " << theirs.fit_percent_mean;
}

// The paper's eq. (11) with all three column blocks on real data (n = 8, s = 15 as in SLICOT's
// deck). The bar is 60 %: an independent implementation of the full eq. (11) fits 67 %,
// the joint least squares 75.5 % (measured here: 66.8 % and 75.5 %). The U_f block alone solved
// through L11^{-1}, which `--bd eq11` used to be, fitted -38 000 %.
TEST_F(DaisyCdPlayer, FullEq11FitsAtLeastSixtyPercent) {
  const std::vector<Experiment> data{experiment_};
  IdentifyOptions options;
  options.block_rows = 15;
  options.order = 8;
  options.stability = StabilityMethod::kNone;
  std::map<BdMethod, double> fit;
  for (BdMethod bd : {BdMethod::kJointLeastSquares, BdMethod::kEq11}) {
    options.bd = bd;
    const IdentifyResult r = identify(data, options);
    fit[bd] = metrics::simulation_fit(r.model, data, r.x0).fit_percent_mean;
    RecordProperty(std::string("fit_") + to_string(bd), std::to_string(fit[bd]));
  }
  EXPECT_GE(fit[BdMethod::kEq11], 60.0)
      << "joint least squares: " << fit[BdMethod::kJointLeastSquares];
}

}  // namespace
}  // namespace locoid
