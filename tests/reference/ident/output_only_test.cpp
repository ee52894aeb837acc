// Output-only PO-MOESP (m = 0, the paper's eq. 20): z_t = A z_{t-1}, y_t = C z_t + v_t from
// several records with one z0 each, never stabilized.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/identify.hpp"
#include "reference/io/daisy.hpp"
#include "tests/data_dir.hpp"

namespace locoid {
namespace {

// Records of y_t = M [a_i r_i^t cos(w_i t + phi_ij)]_i, p channels, one random phase set per
// record, one mixing M for all records.
std::vector<Experiment> sinusoids(std::mt19937_64& rng,
                                  const std::vector<double>& w,
                                  const std::vector<double>& r,
                                  Eigen::Index p,
                                  int records,
                                  Eigen::Index N,
                                  double noise = 0) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> phase(0, 2 * std::numbers::pi);
  const Eigen::Index q = static_cast<Eigen::Index>(w.size());
  Eigen::MatrixXd M(p, q);
  for (Eigen::Index k = 0; k < M.size(); ++k) M.data()[k] = normal(rng);
  std::vector<Experiment> out;
  for (int j = 0; j < records; ++j) {
    Eigen::MatrixXd s(q, N);
    for (Eigen::Index i = 0; i < q; ++i) {
      const double phi = phase(rng), a = 1 + 0.5 * normal(rng);
      for (Eigen::Index t = 0; t < N; ++t)
        s(i, t) = a * std::pow(r[static_cast<std::size_t>(i)], static_cast<double>(t)) *
                  std::cos(w[static_cast<std::size_t>(i)] * static_cast<double>(t) + phi);
    }
    Eigen::MatrixXd y = M * s;
    for (Eigen::Index k = 0; k < y.size(); ++k) y.data()[k] += noise * normal(rng);
    out.push_back({Eigen::MatrixXd(0, N), y});
  }
  return out;
}

// The positive frequencies arg(lambda) of A's eigenvalues (one per conjugate pair), sorted.
std::vector<double> frequencies(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd e = eigenvalues(A);
  std::vector<double> out;
  for (Eigen::Index i = 0; i < e.size(); ++i)
    if (e(i).imag() > 0) out.push_back(std::arg(e(i)));
  std::sort(out.begin(), out.end());
  return out;
}

double free_response_error(const IdentifyResult& r, const std::vector<Experiment>& data) {
  double error = 0, energy = 0;
  for (std::size_t j = 0; j < data.size(); ++j) {
    error += (data[j].y - simulate_free(r.model, r.x0[j], data[j].samples())).squaredNorm();
    energy += data[j].y.squaredNorm();
  }
  return std::sqrt(error / energy);
}

struct SinusoidCase {
  std::vector<double> w, r;
};

class OutputOnlyExact : public ::testing::TestWithParam<SinusoidCase> {};

TEST_P(OutputOnlyExact, RecoversFrequenciesAndFreeResponse) {
  const SinusoidCase& c = GetParam();
  std::mt19937_64 rng(11);
  const auto data = sinusoids(rng, c.w, c.r, 2, 3, 300);
  const IdentifyResult r = identify(data, {});
  ASSERT_EQ(r.status, IdentifyStatus::kSuccess) << r.message;
  ASSERT_EQ(r.order, static_cast<Eigen::Index>(2 * c.w.size()));
  EXPECT_EQ(r.model.inputs(), 0);
  EXPECT_EQ(r.model.B.rows(), r.order);
  EXPECT_EQ(r.model.D.rows(), 2);
  ASSERT_EQ(r.x0.size(), 3u);
  // Not stabilized: auto means none for m = 0.
  EXPECT_EQ(r.stability.method, StabilityMethod::kNone);
  EXPECT_FALSE(r.stability.changed);
  std::vector<double> truth = c.w;
  std::sort(truth.begin(), truth.end());
  const std::vector<double> found = frequencies(r.model.A);
  ASSERT_EQ(found.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR(found[i], truth[i], 1e-6 * truth[i]) << "frequency " << i;
  const Eigen::VectorXcd e = eigenvalues(r.model.A);
  for (Eigen::Index i = 0; i < e.size(); ++i) {
    const double w = std::abs(std::arg(e(i)));
    const auto k = std::min_element(c.w.begin(), c.w.end(), [&](double a, double b) {
      return std::abs(a - w) < std::abs(b - w);
    });
    EXPECT_NEAR(std::abs(e(i)), c.r[static_cast<std::size_t>(k - c.w.begin())], 1e-6);
  }
  EXPECT_LT(free_response_error(r, data), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(
    Sinusoids,
    OutputOnlyExact,
    ::testing::Values(SinusoidCase{{0.3, 0.9, 2.1}, {1.0, 1.0, 1.0}},        // constant
                      SinusoidCase{{0.05, 0.4, 1.7}, {0.999, 0.995, 0.99}},  // slowly decaying
                      SinusoidCase{{0.2, 0.25}, {1.0, 0.998}}));             // close pair

TEST(OutputOnly, ThreeSinusoidsWithNoise) {
  std::mt19937_64 rng(5);
  const std::vector<double> w = {0.3, 0.9, 2.1};
  const auto data = sinusoids(rng, w, {1.0, 1.0, 1.0}, 3, 4, 600, 0.05);
  IdentifyOptions options;
  options.order = 6;
  const IdentifyResult r = identify(data, options);
  const std::vector<double> found = frequencies(r.model.A);
  ASSERT_EQ(found.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(found[i], w[i], 1e-2 * w[i]);
  EXPECT_LT(free_response_error(r, data), 0.1);
}

TEST(OutputOnly, ExplicitStabilityIsStillApplied) {
  // A growing oscillation: none keeps rho > 1; an explicit lmi stabilizes it.
  std::mt19937_64 rng(8);
  const auto data = sinusoids(rng, {0.5, 1.2}, {1.01, 1.0}, 2, 2, 200, 0.01);
  IdentifyOptions options;
  options.order = 4;
  EXPECT_GT(spectral_radius(identify(data, options).model.A), 1);
  options.stability = StabilityMethod::kLmi;
  const IdentifyResult r = identify(data, options);
  EXPECT_TRUE(r.stability.success) << r.stability.message;
  EXPECT_LT(spectral_radius(r.model.A), 1);
}

// DaISy-style file: ASCII, one row per sample, one column per output, no inputs.
TEST(OutputOnly, DaisyStyleFile) {
  std::mt19937_64 rng(21);
  const std::vector<double> w = {0.15, 0.6, 1.4};
  const auto data = sinusoids(rng, w, {0.999, 1.0, 0.997}, 2, 1, 1000);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "locoid_output_only_daisy_style.dat";
  {
    std::ofstream out(file);
    out.precision(17);
    for (Eigen::Index t = 0; t < data[0].samples(); ++t)
      out << data[0].y(0, t) << "  " << data[0].y(1, t) << "\n";
  }
  const Eigen::MatrixXd table = io::read_numeric_table(file);
  std::filesystem::remove(file);
  ASSERT_EQ(table.cols(), 2);
  // Two records from one file: the halves, each with its own z0.
  const Eigen::Index half = table.rows() / 2;
  const std::vector<Experiment> records = {
      {Eigen::MatrixXd(0, half), table.topRows(half).transpose()},
      {Eigen::MatrixXd(0, table.rows() - half), table.bottomRows(table.rows() - half).transpose()}};
  const IdentifyResult r = identify(records, {});
  ASSERT_EQ(r.order, 6) << r.message;
  const std::vector<double> found = frequencies(r.model.A);
  ASSERT_EQ(found.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(found[i], w[i], 1e-6 * w[i]);
  EXPECT_LT(free_response_error(r, records), 1e-6);
}

// A real DaISy record used output-only (the CD player arm's two outputs, input ignored): the
// model has the order asked for, one z0 per record, is not stabilized (A exactly the
// unconstrained estimate) and each z0 is the least-squares start of its record's free response:
// a step along any coordinate of z0 only worsens it. The outputs are driven by the ignored
// input, so the free response explains little of them (relative error 0.994 measured), but
// still more than z0 = 0 (error 1). Skipped without the data.
TEST(OutputOnly, DaisyCdPlayerOutputs) {
  const std::filesystem::path path = locoid::test::data_dir() / "daisy/CD_player_arm.dat";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "DaISy data not found: " << path;
  const Eigen::MatrixXd table = io::read_numeric_table(path);
  const Eigen::Index half = table.rows() / 2;
  const std::vector<Experiment> records = {
      {Eigen::MatrixXd(0, half), table.topRows(half).rightCols(2).transpose()},
      {Eigen::MatrixXd(0, table.rows() - half),
       table.bottomRows(table.rows() - half).rightCols(2).transpose()}};
  IdentifyOptions options;
  options.order = 8;
  options.block_rows = 15;
  const IdentifyResult r = identify(records, options);
  ASSERT_NE(r.status, IdentifyStatus::kStabilityNotEnforced) << r.message;
  ASSERT_EQ(r.order, 8);
  EXPECT_EQ(r.model.inputs(), 0);
  EXPECT_EQ(r.stability.method, StabilityMethod::kNone);
  EXPECT_FALSE(r.stability.changed);
  options.stability = StabilityMethod::kNone;
  EXPECT_EQ(r.model.A, identify(records, options).model.A);
  ASSERT_TRUE(r.model.A.allFinite() && r.model.C.allFinite());
  ASSERT_EQ(r.x0.size(), 2u);
  const double error = free_response_error(r, records);
  RecordProperty("free_response_error", std::to_string(error));
  EXPECT_LT(error, 1.0);
  for (std::size_t j = 0; j < 2; ++j) {
    ASSERT_EQ(r.x0[j].size(), 8);
    for (Eigen::Index k = 0; k < 8; ++k)
      for (double step : {1e-3, -1e-3}) {
        IdentifyResult moved = r;
        moved.x0[j](k) += step * std::max(1.0, std::abs(r.x0[j](k)));
        EXPECT_GT(free_response_error(moved, records), error)
            << "record " << j << " z0(" << k << ")";
      }
  }
}

}  // namespace
}  // namespace locoid
