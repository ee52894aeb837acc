// identify() near the minimum record length: every R factor, B/D and x0 path, orders up to s - 1,
// m and p in 0..3 and the locomotion chains' shapes. The only outcomes allowed are a model (of
// the right shapes, finite, with any status) or std::invalid_argument for data that cannot be
// identified; never a logic_error (a LAPACK argument error is our bug) and never a crash.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <utility>

#include "reference/ident/identify.hpp"
#include "synthetic/random_system.hpp"

namespace locoid {
namespace {

struct Shape {
  Eigen::Index m, p, max_block_rows;
};

// Small systems (m, p in 0..3) and the chains of the locomotion model (preprocessing m = 0,
// p = 3; pelvis-spine m = 4, p = 3; limbs m = 3, p = 12..24), with s kept small for the chains
// so that one case stays in the milliseconds (the property runs in the ASan build too).
Shape draw_shape() {
  if (*rc::gen::inRange(0, 4) == 0) {
    return *rc::gen::element(
        Shape{0, 3, 4}, Shape{4, 3, 4}, Shape{3, 12, 3}, Shape{3, 18, 2}, Shape{3, 24, 2});
  }
  return {*rc::gen::inRange<Eigen::Index>(0, 4), *rc::gen::inRange<Eigen::Index>(0, 4), 6};
}

// The shortest records identify() accepts: every N_j >= 2s and J (N - 2s + 1) >= 2s(m + p).
Eigen::Index minimum_samples(Eigen::Index s, Eigen::Index m, Eigen::Index p, Eigen::Index J) {
  const Eigen::Index rows = 2 * s * (m + p);
  return std::max(2 * s, 2 * s - 1 + (rows + J - 1) / J);
}

// Records of a random system (noise-free or noisy), or plain white noise (no system at all, the
// identified A is often unstable). p = 0 keeps the inputs of a p = 1 draw and drops the output.
std::vector<Experiment> draw_experiments(Eigen::Index m,
                                         Eigen::Index p,
                                         Eigen::Index J,
                                         Eigen::Index N) {
  synthetic::SystemSpec system;
  system.n = *rc::gen::inRange<Eigen::Index>(1, 5);
  system.m = m;
  system.p = std::max<Eigen::Index>(p, 1);
  system.max_pole_radius = 0.95;
  synthetic::ExperimentSpec spec;
  spec.experiments = J;
  spec.samples_min = spec.samples_max = N;
  spec.snr_db = *rc::gen::element(std::numeric_limits<double>::infinity(), 20.0);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  std::vector<Experiment> out = synthetic::random_problem(seed, system, spec).experiments;
  if (*rc::gen::inRange(0, 4) == 0) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    for (Experiment& e : out)
      for (Eigen::Index i = 0; i < e.y.size(); ++i) e.y.data()[i] = normal(rng);
  }
  if (p == 0)
    for (Experiment& e : out) e.y.resize(0, e.u.cols());
  return out;
}

IdentifyOptions draw_options(Eigen::Index s, Eigen::Index m) {
  IdentifyOptions o;
  o.block_rows = s;
  o.order = *rc::gen::inRange<Eigen::Index>(0, s);  // 0 = automatic
  o.order_rule = *rc::gen::element(OrderRule::kNoiseFloor, OrderRule::kLargestGap);
  o.rfactor = *rc::gen::element(RFactorStrategy::kDenseQr,
                                RFactorStrategy::kStream,
                                RFactorStrategy::kGram,
                                RFactorStrategy::kAuto);
  o.bd = m > 0 ? *rc::gen::element(BdMethod::kJointLeastSquares, BdMethod::kEq11)
               : BdMethod::kJointLeastSquares;
  o.x0 = *rc::gen::element(X0Method::kLeastSquares, X0Method::kEq16);
  o.feedthrough = *rc::gen::arbitrary<bool>();
  o.remove_operating_point = *rc::gen::arbitrary<bool>();
  o.stability = *rc::gen::element(StabilityMethod::kAuto,
                                  StabilityMethod::kNone,
                                  StabilityMethod::kPad,
                                  StabilityMethod::kConstraintGeneration);
  return o;
}

RC_GTEST_PROP(IdentifyNearMinimumLength, ReturnsAModelOrADataError, ()) {
  const Shape shape = draw_shape();
  const Eigen::Index s = *rc::gen::inRange<Eigen::Index>(2, shape.max_block_rows + 1);
  const Eigen::Index J = *rc::gen::inRange<Eigen::Index>(1, 3);
  const Eigen::Index N_min = minimum_samples(s, shape.m, shape.p, J);
  // Two lengths below the minimum check that those are refused as data errors.
  const Eigen::Index N = N_min + *rc::gen::inRange<Eigen::Index>(-2, 61);
  const std::vector<Experiment> experiments = draw_experiments(shape.m, shape.p, J, N);
  const IdentifyOptions options = draw_options(s, shape.m);
  RC_CLASSIFY(N < N_min, "below the minimum");
  RC_CLASSIFY(shape.p == 0, "p = 0");
  IdentifyResult r;
  try {
    r = identify(experiments, options);
  } catch (const std::invalid_argument&) {
    // A data error is the answer only for data that cannot be identified.
    RC_ASSERT(N < N_min || shape.p == 0);
    return;
  }
  RC_ASSERT(N >= N_min);
  RC_ASSERT(shape.p > 0);
  const Eigen::Index n = r.order, m = shape.m, p = shape.p;
  if (r.status != IdentifyStatus::kNumericalFailure) {
    RC_ASSERT(n >= 1);
    RC_ASSERT(n < s);
  }
  RC_ASSERT(r.model.A.rows() == n && r.model.A.cols() == n);
  RC_ASSERT(r.model.B.rows() == n && r.model.B.cols() == m);
  RC_ASSERT(r.model.C.rows() == p && r.model.C.cols() == n);
  RC_ASSERT(r.model.D.rows() == p && r.model.D.cols() == m);
  RC_ASSERT(r.x0.size() == experiments.size());
  for (const Eigen::VectorXd& x0 : r.x0) RC_ASSERT(x0.size() == n && x0.allFinite());
  RC_ASSERT(r.model.A.allFinite() && r.model.B.allFinite() && r.model.C.allFinite() &&
            r.model.D.allFinite());
  RC_ASSERT((r.status == IdentifyStatus::kSuccess) == r.message.empty());
}

// The record that made dgeqrf see a NaN (an unstable first A whose simulated regressors
// overflowed): one input, one output, N = 532, n = 19, s = 20, as `locoid synth lti --states 4
// --inputs 1 --outputs 1 --experiments 1 --samples 532 --snr 20` draws it.
TEST(IdentifyNearMinimumLength, OverflowingRegressorsGiveAStatusNotALapackError) {
  synthetic::SystemSpec system;
  system.n = 4;
  system.m = 1;
  system.p = 1;
  synthetic::ExperimentSpec spec;
  spec.experiments = 1;
  spec.samples_min = spec.samples_max = 532;
  spec.snr_db = 20;
  const std::vector<Experiment> experiments =
      synthetic::random_problem(1, system, spec).experiments;
  for (const BdMethod bd : {BdMethod::kJointLeastSquares, BdMethod::kEq11}) {
    IdentifyOptions o;
    o.order = 19;
    o.block_rows = 20;
    o.bd = bd;
    o.stability = StabilityMethod::kNone;  // keep the unstable A whose regressors overflow
    IdentifyResult r;
    ASSERT_NO_THROW(r = identify(experiments, o)) << to_string(bd);
    EXPECT_EQ(r.order, 19);
    EXPECT_TRUE(r.model.A.allFinite() && r.model.B.allFinite() && r.model.D.allFinite());
  }
}

}  // namespace
}  // namespace locoid
