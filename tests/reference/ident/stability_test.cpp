// Stability enforcement: the CSDP wrapper, each method's guarantee (rho(A) < 1 for any data), the
// already-stable case, independence from the initial states, and the hard regime of marginal
// systems with noisy short records.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <string>

#include "reference/ident/detail/message_text.hpp"
#include "reference/ident/detail/sdp_solver.hpp"
#include "reference/ident/eigenvalues.hpp"
#include "reference/ident/identify.hpp"
#include "stability_systems.hpp"

namespace locoid {
namespace {

constexpr StabilityMethod kEnforcing[] = {
    StabilityMethod::kLmi, StabilityMethod::kConstraintGeneration, StabilityMethod::kPad};

IdentifyOptions options_for(StabilityMethod method, Eigen::Index order = 0) {
  IdentifyOptions o;
  o.stability = method;
  o.order = order;
  return o;
}

// The coefficients of det(z I - A) (highest first, 1 dropped), a similarity invariant of A. Why
// not the eigenvalues: a pair of nearly equal poles moves by the square root of a perturbation of
// A (two clustered poles near -1 moved 6e-5 between two enforced A within CSDP's 1e-8 of each
// other), the coefficients only by about the perturbation.
Eigen::VectorXd characteristic_polynomial(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd e = eigenvalues(A);
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(e.size() + 1);
  c(0) = 1;
  for (Eigen::Index k = 0; k < e.size(); ++k)
    for (Eigen::Index j = k + 1; j >= 1; --j) c(j) -= e(k) * c(j - 1);
  return c.tail(e.size()).real();
}

TEST(SdpSolver, SolvesATwoByTwoLmi) {
  // min y s.t. [[y, 1], [1, y]] >= 0: y = 1.
  detail::SdpProblem sdp;
  sdp.blocks = {{2}};
  sdp.coeffs.resize(1);
  sdp.cost = Eigen::VectorXd::Ones(1);
  sdp.add(0, 0, 0, 0, 1);
  sdp.add(0, 0, 1, 1, 1);
  sdp.add_constant(0, 0, 1, -1);
  const detail::SdpSolution s = detail::solve_sdp(sdp);
  ASSERT_EQ(s.code, 0) << detail::csdp_status(s.code);
  EXPECT_NEAR(s.y(0), 1, 1e-6);
  EXPECT_GT(s.iterations, 0);
}

TEST(SdpSolver, RejectsAVariableInNoBlock) {
  detail::SdpProblem sdp;
  sdp.blocks = {{1}};
  sdp.coeffs.resize(2);
  sdp.cost = Eigen::VectorXd::Ones(2);
  sdp.add(0, 0, 0, 0, 1);
  EXPECT_THROW(detail::solve_sdp(sdp), std::invalid_argument);
}

// ||y - y_sim||_F / ||y||_F over all experiments, each simulated from its x0 (the report's fit).
double output_error(const StateSpaceModel& model,
                    const std::vector<Eigen::VectorXd>& x0,
                    const std::vector<Experiment>& data) {
  double error = 0, energy = 0;
  for (std::size_t j = 0; j < data.size(); ++j) {
    error += (data[j].y - simulate(model, data[j].u, x0[j])).squaredNorm();
    energy += data[j].y.squaredNorm();
  }
  return std::sqrt(error / energy);
}

// A marginal system, 10 dB, 200 samples: where unconstrained PO-MOESP is usually unstable.
std::vector<Experiment> marginal_records(std::uint64_t seed, StateSpaceModel* truth = nullptr) {
  std::mt19937_64 rng(seed);
  const StateSpaceModel s = testing::system_with_radius(rng, 4, 1, 2, 0.999, 0.999);
  if (truth != nullptr) *truth = s;
  return testing::records_of(s, rng, 1, 200, 10);
}

TEST(Stability, EveryMethodStabilizesAnUnstableEstimate) {
  // Find a seed whose unconstrained estimate is unstable (most are at radius 0.999 and 10 dB).
  for (std::uint64_t seed = 1; seed < 40; ++seed) {
    const auto data = marginal_records(seed);
    const IdentifyResult none = identify(data, options_for(StabilityMethod::kNone, 4));
    if (spectral_radius(none.model.A) < 1) continue;
    for (StabilityMethod method : kEnforcing) {
      const IdentifyResult r = identify(data, options_for(method, 4));
      const StabilityReport& rep = r.stability;
      SCOPED_TRACE(to_string(method));
      EXPECT_NE(r.status, IdentifyStatus::kStabilityNotEnforced) << r.message;
      EXPECT_TRUE(rep.success) << rep.message;
      EXPECT_TRUE(rep.changed);
      EXPECT_FALSE(rep.already_stable);
      EXPECT_LT(spectral_radius(r.model.A), 1);
      EXPECT_DOUBLE_EQ(rep.rho_after, spectral_radius(r.model.A));
      EXPECT_DOUBLE_EQ(rep.rho_before, spectral_radius(none.model.A));
      EXPECT_GE(rep.residual_increase, 0);
      if (method != StabilityMethod::kPad) {
        EXPECT_LE(rep.rho_after, 1 - rep.margin + 1e-12);
        EXPECT_EQ(rep.solver_status, "solved");
        EXPECT_GT(rep.iterations, 0);
      }
      // B, D and x0 were estimated again for the new A: the reported fit is the returned
      // model's, its B, D and x0 are least-squares optimal for that A (a step along B, D or
      // an x0 only worsens it), and fit_increase compares it with the unconstrained model's.
      const double fit = output_error(r.model, r.x0, data);
      EXPECT_NEAR(rep.fit_after, fit, 1e-12 * fit);
      EXPECT_NEAR(rep.fit_before, none.stability.fit_after, 1e-12);
      EXPECT_NEAR(rep.fit_before, output_error(none.model, none.x0, data), 1e-12);
      EXPECT_DOUBLE_EQ(rep.fit_increase, relative_increase(rep.fit_before, rep.fit_after));
      EXPECT_GE(rep.residual_after, rep.residual_before);
      for (double step : {1e-4, -1e-4}) {
        StateSpaceModel b = r.model, d = r.model;
        b.B.array() += step;
        d.D.array() += step;
        std::vector<Eigen::VectorXd> x0 = r.x0;
        x0[0].array() += step;
        EXPECT_GT(output_error(b, r.x0, data), fit);
        EXPECT_GT(output_error(d, r.x0, data), fit);
        EXPECT_GT(output_error(r.model, x0, data), fit);
      }
    }
    return;
  }
  GTEST_SKIP() << "no unstable unconstrained estimate among the seeds";
}

TEST(Stability, DefaultIsLmiWhenUnstableAndNoneForOutputOnly) {
  const auto data = marginal_records(3);
  ASSERT_GE(spectral_radius(identify(data, options_for(StabilityMethod::kNone, 4)).model.A), 1)
      << "seed 3 must give an unstable unconstrained estimate";
  const IdentifyResult r = identify(data, options_for(StabilityMethod::kAuto, 4));
  EXPECT_EQ(r.stability.method, StabilityMethod::kLmi);
  EXPECT_TRUE(r.stability.changed);
  EXPECT_LE(spectral_radius(r.model.A), 1 - r.stability.margin + 1e-12);
  // The same outputs without the inputs (m = 0, eq. 20): not stabilized, A left as identified.
  std::vector<Experiment> output_only;
  for (const Experiment& e : data) output_only.push_back({Eigen::MatrixXd(0, e.samples()), e.y});
  const IdentifyResult free = identify(output_only, options_for(StabilityMethod::kAuto, 4));
  const IdentifyResult none = identify(output_only, options_for(StabilityMethod::kNone, 4));
  EXPECT_EQ(free.stability.method, StabilityMethod::kNone);
  EXPECT_FALSE(free.stability.changed);
  EXPECT_EQ(free.model.A, none.model.A);
}

// Whenever the stability step changes A the result says so, with both radii and what it cost in
// fit: a "success" must not hide that the unconstrained estimate was unstable.
TEST(Stability, AChangedEstimateGivesOneWarningWithBothRadii) {
  const auto data = marginal_records(3);
  const IdentifyResult unconstrained = identify(data, options_for(StabilityMethod::kNone, 4));
  ASSERT_GE(spectral_radius(unconstrained.model.A), 1);
  EXPECT_TRUE(unconstrained.warnings.empty());
  const IdentifyResult r = identify(data, options_for(StabilityMethod::kLmi, 4));
  ASSERT_TRUE(r.stability.changed);
  ASSERT_EQ(r.warnings.size(), 1u);
  const std::string& w = r.warnings.front();
  EXPECT_EQ(w.rfind("the unconstrained estimate was unstable (rho " +
                        detail::rho_text(r.stability.rho_before) + "); stabilized to " +
                        detail::rho_text(r.stability.rho_after) + " by lmi (fit ",
                    0),
            0u)
      << w;
  EXPECT_NE(w.find(" points on the estimation data)"), std::string::npos) << w;
}

// 4 significant digits, and more where fewer would print a radius beside 1 as 1 ("1 > 1").
TEST(Stability, RadiiPrintWithTheDigitsThatMatter) {
  EXPECT_EQ(detail::rho_text(6.6134), "6.613");
  EXPECT_EQ(detail::rho_text(0.999), "0.999");
  EXPECT_EQ(detail::rho_text(1.0049), "1.005");
  EXPECT_EQ(detail::rho_text(1.00004), "1.00004");
  EXPECT_EQ(detail::rho_text(0.99996), "0.99996");
  EXPECT_EQ(detail::rho_text(1.0), "1");
}

TEST(Stability, MethodNamesRoundTrip) {
  for (StabilityMethod m : {StabilityMethod::kAuto,
                            StabilityMethod::kNone,
                            StabilityMethod::kLmi,
                            StabilityMethod::kConstraintGeneration,
                            StabilityMethod::kPad})
    EXPECT_EQ(parse_enum<StabilityMethod>(to_string(m), "stability"), m);
  EXPECT_THROW(parse_enum<StabilityMethod>("lyapunov", "stability"), std::invalid_argument);
}

// For any data (unstable, marginal or stable truth; short records; heavy noise) every enforced
// model has rho(A) < 1, and lmi and cg also honour the margin.
RC_GTEST_PROP(StabilityProperty, EveryEnforcedModelIsStable, ()) {
  const Eigen::Index n = *rc::gen::inRange(1, 6), m = *rc::gen::inRange(1, 3),
                     p = *rc::gen::inRange(1, 4);
  const double radius = *rc::gen::element(0.9, 0.98, 0.999, 1.0, 1.02, 1.08);
  const double snr = *rc::gen::element(0.0, 5.0, 10.0, 20.0, 40.0);
  const Eigen::Index N = *rc::gen::inRange(60, 300);
  const int count = *rc::gen::inRange(1, 4);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint32_t>());
  const StateSpaceModel truth = testing::system_with_radius(rng, n, m, p, radius, radius);
  const auto data = testing::records_of(truth, rng, count, N, snr);
  for (StabilityMethod method : kEnforcing) {
    const IdentifyResult r = identify(data, options_for(method));
    RC_CLASSIFY(!r.stability.already_stable, "enforced");
    RC_ASSERT(r.stability.success);
    RC_ASSERT(spectral_radius(r.model.A) < 1.0);
    if (method != StabilityMethod::kPad)
      RC_ASSERT(spectral_radius(r.model.A) <= 1 - r.stability.margin + 1e-12);
    RC_ASSERT(r.model.A.allFinite() && r.model.B.allFinite() && r.model.D.allFinite());
  }
}

// When the unconstrained A is already stable, lmi and cg leave the transfer function unchanged.
RC_GTEST_PROP(StabilityProperty, StableEstimatesAreLeftUnchanged, ()) {
  const Eigen::Index n = *rc::gen::inRange(1, 6), m = *rc::gen::inRange(1, 3),
                     p = *rc::gen::inRange(1, 4);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint32_t>());
  const StateSpaceModel truth = testing::system_with_radius(rng, n, m, p, 0.3, 0.8);
  const auto data = testing::records_of(truth, rng, 2, 400, 30);
  const IdentifyResult none = identify(data, options_for(StabilityMethod::kNone, n));
  RC_PRE(spectral_radius(none.model.A) <= 1 - IdentifyOptions{}.stability_margin);
  for (StabilityMethod method : {StabilityMethod::kLmi, StabilityMethod::kConstraintGeneration}) {
    const IdentifyResult r = identify(data, options_for(method, n));
    RC_ASSERT(r.stability.already_stable);
    RC_ASSERT(!r.stability.changed);
    const double scale = markov_parameters(none.model, 30).norm();
    RC_ASSERT((markov_parameters(r.model, 30) - markov_parameters(none.model, 30)).norm() <=
              1e-10 * scale);
  }
}

// The stabilized A depends only on the data's column space (range of Gamma_s), not on the
// experiments' initial states: noise-free records of an unstable or marginal system with
// different x0 give the same enforced A up to similarity (docs/stability.md, "Basis"). cg
// failed this with some seeds while its QPs were CSDP's: where CSDP stopped short of its
// tolerances (its code 5) on one data set, the cut QP's answer was another point, and the poles
// differed by 1e-3 (seed 5232188208474293956).
RC_GTEST_PROP(StabilityProperty, IndependentOfInitialStates, ()) {
  const Eigen::Index n = *rc::gen::inRange(1, 5), m = *rc::gen::inRange(1, 3),
                     p = *rc::gen::inRange(1, 3);
  const double radius = *rc::gen::element(0.995, 1.0, 1.01, 1.03);
  const std::uint32_t seed = *rc::gen::arbitrary<std::uint32_t>();
  std::mt19937_64 rng(seed);
  const StateSpaceModel truth = testing::system_with_radius(rng, n, m, p, radius, radius);
  // The same inputs twice (same seed), different initial states (scale 0.2 vs 3).
  std::mt19937_64 rng_a(seed + 1), rng_b(seed + 1);
  const auto a =
      testing::records_of(truth, rng_a, 2, 150, std::numeric_limits<double>::infinity(), 0.2);
  auto b = testing::records_of(truth, rng_b, 2, 150, std::numeric_limits<double>::infinity(), 0.2);
  std::mt19937_64 rng_x0(seed + 2);
  std::normal_distribution<double> normal;
  for (Experiment& e : b) {
    Eigen::VectorXd dx0(n);
    for (Eigen::Index k = 0; k < n; ++k) dx0(k) = 3 * normal(rng_x0);
    e.y += simulate_free(StateSpaceModel{truth.A, truth.B, truth.C, truth.D}, dx0, e.samples());
  }
  for (StabilityMethod method : kEnforcing) {
    const IdentifyResult ra = identify(a, options_for(method, n));
    const IdentifyResult rb = identify(b, options_for(method, n));
    RC_ASSERT(ra.stability.already_stable == rb.stability.already_stable);
    const Eigen::VectorXd ca = characteristic_polynomial(ra.model.A),
                          cb = characteristic_polynomial(rb.model.A);
    RC_LOG() << to_string(method) << ": " << ra.stability.message << " / " << rb.stability.message
             << " " << (ca - cb).norm() << " det(zI - A) coefficients " << ca.transpose() << "\n";
    // lmi: CSDP stops at a relative duality gap of 1e-8, and at a flat optimum (poles on the
    // boundary, the residual quadratic around them) that leaves the argument free by about
    // sqrt(1e-8) = 1e-4 (a triple pole at -0.998: coefficients 1.4e-4 apart); 1e-3 is ten times
    // that. cg's QPs are exact and pad is closed form: both to rounding, amplified by the
    // conditioning of the least squares (1e-9).
    RC_ASSERT((ca - cb).norm() <= (method == StabilityMethod::kLmi ? 1e-3 : 1e-9));
  }
}

// The hard regime: poles at radius 0.98 to 0.999, 10 to 20 dB, one record of 100 samples (100
// seeded cases). Unconstrained PO-MOESP is unstable on some of them; every enforcing method must
// return rho(A) < 1 on every one of those (lmi and cg: rho <= 1 - margin), with B, D and x0
// finite, and the unconstrained Gamma_s residual as a lower bound. How much fit and H-infinity
// error each method costs there is a measurement, not a pass/fail property: the suite's
// stability cases report it (docs/suite.md, "stability").
TEST(StabilityComparison, MarginalSystemsNoisyShortRecords) {
  constexpr Eigen::Index kSamples = 100;
  int unstable = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    const double radius = 0.98 + 0.019 * static_cast<double>((seed - 1) % 4) / 3;
    const double snr = 10 + 10 * static_cast<double>((seed - 1) % 3) / 2;
    const Eigen::Index n = 2 + 2 * static_cast<Eigen::Index>(seed % 2);
    const StateSpaceModel truth = testing::system_with_radius(rng, n, 1, 2, radius, radius);
    const auto data = testing::records_of(truth, rng, 1, kSamples, snr);
    const IdentifyResult unc = identify(data, options_for(StabilityMethod::kNone, n));
    if (spectral_radius(unc.model.A) < 1) continue;
    ++unstable;
    for (StabilityMethod method : kEnforcing) {
      SCOPED_TRACE(std::string(to_string(method)) + ", seed " + std::to_string(seed));
      const IdentifyResult r = identify(data, options_for(method, n));
      EXPECT_TRUE(r.stability.success) << r.stability.message;
      EXPECT_LT(spectral_radius(r.model.A), 1);
      if (method != StabilityMethod::kPad) {
        EXPECT_LE(spectral_radius(r.model.A), 1 - r.stability.margin + 1e-12);
      }
      EXPECT_TRUE(r.model.B.allFinite() && r.model.D.allFinite());
      EXPECT_TRUE(std::all_of(
          r.x0.begin(), r.x0.end(), [](const Eigen::VectorXd& x) { return x.allFinite(); }));
      EXPECT_GE(r.stability.residual_after, unc.stability.residual_before);
    }
  }
  RecordProperty("unstable_cases", unstable);
  EXPECT_GT(unstable, 0) << "no case exercises the enforcement";
}

}  // namespace
}  // namespace locoid
