#include "synthetic/random_system.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/singular_values.hpp"
#include "synthetic/detail/random.hpp"

namespace locoid::synthetic {
namespace {

// Eigenvalues of A = T J T^-1 are computed with error ~ cond(T) eps ||A|| (J is normal); with
// cond(T) <= 100 that is far below this.
constexpr double kPoleTol = 1e-10;

Eigen::VectorXcd poles_of(const StateSpaceModel& model) { return eigenvalues(model.A); }

Eigen::Index complex_count(const Eigen::VectorXcd& poles) {
  Eigen::Index count = 0;
  for (const auto& z : poles) count += std::abs(z.imag()) > 1e-9 ? 1 : 0;
  return count;
}

double min_singular_value(const Eigen::MatrixXd& M) {
  const Eigen::VectorXd sv = singular_values(M);
  return sv(sv.size() - 1) / sv(0);
}

TEST(RandomSystem, ShapesAndDefaults) {
  std::mt19937_64 rng(1);
  const StateSpaceModel model = random_system(rng, SystemSpec{});
  EXPECT_EQ(model.states(), 4);
  EXPECT_EQ(model.inputs(), 2);
  EXPECT_EQ(model.outputs(), 3);
  EXPECT_EQ(model.D.rows(), 3);
  EXPECT_EQ(model.D.cols(), 2);
  EXPECT_NO_THROW(validate_model(model, "test"));
}

TEST(RandomSystem, DeterministicBySeed) {
  std::mt19937_64 a(42), b(42), c(43);
  const StateSpaceModel x = random_system(a, SystemSpec{}), y = random_system(b, SystemSpec{});
  const StateSpaceModel z = random_system(c, SystemSpec{});
  EXPECT_EQ(x.A, y.A);
  EXPECT_EQ(x.B, y.B);
  EXPECT_EQ(x.C, y.C);
  EXPECT_EQ(x.D, y.D);
  EXPECT_NE(x.A, z.A);
}

TEST(RandomSystem, SameNumbersOnEveryPlatform) {
  // The transforms are our own, so these values are fixed by the mt19937_64 stream alone (which
  // the standard specifies bit for bit). A change here changes every stored baseline.
  std::mt19937_64 rng(2024);
  const double u = detail::uniform01(rng);
  EXPECT_EQ(u, static_cast<double>(std::mt19937_64(2024)() >> 11) * 0x1.0p-53);
  std::mt19937_64 again(7), twice(7);
  EXPECT_EQ(detail::gaussian(again), detail::gaussian(twice));
}

TEST(RandomSystem, PoleLayoutRespected) {
  std::mt19937_64 rng(3);
  SystemSpec spec;
  spec.n = 9;
  spec.min_pole_radius = 0.4;
  spec.max_pole_radius = 0.8;
  spec.complex_fraction = 0.5;  // round(0.5 * 9 / 2) = 2 pairs, 5 real poles
  const StateSpaceModel model = random_system(rng, spec);
  const Eigen::VectorXcd poles = poles_of(model);
  EXPECT_EQ(complex_count(poles), 4);
  for (const auto& z : poles) {
    EXPECT_GE(std::abs(z), spec.min_pole_radius - kPoleTol) << z;
    EXPECT_LE(std::abs(z), spec.max_pole_radius + kPoleTol) << z;
  }
  EXPECT_NEAR(spectral_radius(model.A), spec.max_pole_radius, kPoleTol);
}

TEST(RandomSystem, AllRealAndAllComplex) {
  std::mt19937_64 rng(4);
  SystemSpec spec;
  spec.n = 6;
  spec.complex_fraction = 0.0;
  EXPECT_EQ(complex_count(poles_of(random_system(rng, spec))), 0);
  spec.complex_fraction = 1.0;
  EXPECT_EQ(complex_count(poles_of(random_system(rng, spec))), 6);
  spec.n = 5;  // odd: two pairs and one real pole
  EXPECT_EQ(complex_count(poles_of(random_system(rng, spec))), 4);
}

TEST(RandomSystem, UnstableRadiusAllowed) {
  std::mt19937_64 rng(5);
  SystemSpec spec;
  spec.min_pole_radius = 1.01;
  spec.max_pole_radius = 1.2;
  const StateSpaceModel model = random_system(rng, spec);
  EXPECT_NEAR(spectral_radius(model.A), 1.2, kPoleTol);
}

TEST(RandomSystem, FeedthroughOff) {
  std::mt19937_64 rng(6);
  SystemSpec spec;
  spec.feedthrough = false;
  EXPECT_TRUE(random_system(rng, spec).D.isZero(0.0));
}

TEST(RandomSystem, OutputOnly) {
  std::mt19937_64 rng(7);
  SystemSpec spec;
  spec.m = 0;
  const StateSpaceModel model = random_system(rng, spec);
  EXPECT_EQ(model.B.rows(), 4);
  EXPECT_EQ(model.B.cols(), 0);
  EXPECT_EQ(model.D.cols(), 0);
}

TEST(RandomSystem, ControllableAndObservable) {
  std::mt19937_64 rng(8);
  SystemSpec spec;
  spec.n = 5;
  spec.m = 1;
  spec.p = 1;
  for (int trial = 0; trial < 20; ++trial) {
    const StateSpaceModel model = random_system(rng, spec);
    Eigen::MatrixXd ctrb(5, 5), obsv(5, 5);
    Eigen::MatrixXd AkB = model.B, CAk = model.C;
    for (int k = 0; k < 5; ++k) {
      ctrb.col(k) = AkB;
      obsv.row(k) = CAk;
      AkB = model.A * AkB;
      CAk = CAk * model.A;
    }
    // For n = 5 the Krylov matrices are still usable: generically far from rank deficient.
    EXPECT_GT(min_singular_value(ctrb), 1e-10);
    EXPECT_GT(min_singular_value(obsv), 1e-10);
  }
}

TEST(RandomSystem, StateBasisConditionReachesA) {
  // A = T J T^-1: the eigenvector matrix of A has (up to column scaling) the conditioning of T.
  // With J diagonal (all real poles) the eigenvectors of A are T's columns, so cond(V) after
  // normalizing the columns is near cond(T) and, for cond(T) = 1e4, far above 1.
  std::mt19937_64 rng(9);
  SystemSpec spec;
  spec.n = 6;
  spec.complex_fraction = 0.0;
  spec.state_basis_condition = 1.0;
  const EigenDecomposition well = eigen_decomposition(random_system(rng, spec).A);
  spec.state_basis_condition = 1e4;
  const EigenDecomposition ill = eigen_decomposition(random_system(rng, spec).A);
  auto cond = [](const Eigen::MatrixXcd& V) {
    const Eigen::VectorXd sv = singular_values(V);
    return sv(0) / sv(sv.size() - 1);
  };
  EXPECT_NEAR(cond(well.vectors), 1.0, 1e-9);  // A is symmetric when T is orthogonal
  EXPECT_GT(cond(ill.vectors), 10.0);
  // Van der Sluis: equilibrating the columns costs at most a factor sqrt(n).
  EXPECT_LE(cond(ill.vectors), std::sqrt(6.0) * 1e4);
}

TEST(RandomSystem, RandomOrthogonalIsOrthogonal) {
  std::mt19937_64 rng(10);
  const Eigen::MatrixXd Q = detail::random_orthogonal(rng, 7);
  EXPECT_TRUE((Q.transpose() * Q).isIdentity(1e-13));
}

TEST(RandomSystem, RejectsBadSpecs) {
  std::mt19937_64 rng(11);
  auto with = [](auto edit) {
    SystemSpec spec;
    edit(spec);
    return spec;
  };
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.n = 0; })), std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.m = -1; })), std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.p = 0; })), std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.min_pole_radius = 0; })),
               std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.max_pole_radius = std::nan(""); })),
               std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.min_pole_radius = 0.99; })),
               std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.complex_fraction = 1.5; })),
               std::invalid_argument);
  EXPECT_THROW(random_system(rng, with([](SystemSpec& s) { s.state_basis_condition = 0.5; })),
               std::invalid_argument);
}

TEST(RandomSystem, ImpossibleLayoutThrowsWithHint) {
  // One input, five real poles of modulus 0.5: the signs give only two distinct values, so some
  // pole repeats and a single input cannot reach both of its eigenvectors.
  std::mt19937_64 rng(12);
  SystemSpec spec;
  spec.n = 5;
  spec.m = 1;
  spec.complex_fraction = 0.0;
  spec.min_pole_radius = spec.max_pole_radius = 0.5;
  try {
    random_system(rng, spec);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hint"), std::string::npos) << e.what();
  }
}

RC_GTEST_PROP(RandomSystemProperty, PolesInsideTheRequestedAnnulus, ()) {
  SystemSpec spec;
  spec.n = *rc::gen::inRange<Eigen::Index>(1, 13);
  spec.m = *rc::gen::inRange<Eigen::Index>(0, 4);
  spec.p = *rc::gen::inRange<Eigen::Index>(1, 4);
  spec.min_pole_radius = 0.1 + 0.8 * *rc::gen::inRange(0, 100) / 100.0;
  spec.max_pole_radius = spec.min_pole_radius + 0.5 * *rc::gen::inRange(1, 100) / 100.0;
  spec.complex_fraction = *rc::gen::inRange(0, 11) / 10.0;
  spec.state_basis_condition = *rc::gen::element(1.0, 10.0, 100.0);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  const StateSpaceModel model = random_system(rng, spec);
  const Eigen::VectorXcd poles = poles_of(model);
  const auto pairs = std::min<Eigen::Index>(
      spec.n / 2, std::llround(spec.complex_fraction * static_cast<double>(spec.n) / 2));
  RC_ASSERT(complex_count(poles) == 2 * pairs);
  for (const auto& z : poles) {
    RC_ASSERT(std::abs(z) >= spec.min_pole_radius - kPoleTol);
    RC_ASSERT(std::abs(z) <= spec.max_pole_radius + kPoleTol);
  }
  RC_ASSERT(std::abs(spectral_radius(model.A) - spec.max_pole_radius) < kPoleTol);
}

}  // namespace
}  // namespace locoid::synthetic
