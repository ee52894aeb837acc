/// @file
/// One locomotion model against another made from the same captures by the same computation
/// split differently (ranks of learn_locomotion, `mpirun locoid learn`): every sub-model's
/// matrices, x0, singular values and status, and the turn response.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "reference/locomotion/locomotion_model.hpp"

namespace locoid::test {

// The same identification on another rank: the same sums in the same order, so equal to
// rounding at most (the bound leaves room for a BLAS that splits its sums by alignment).
constexpr double kRelTol = 1e-10;

inline void expect_close(const Eigen::MatrixXd& expected,
                         const Eigen::MatrixXd& got,
                         const std::string& what) {
  ASSERT_EQ(expected.rows(), got.rows()) << what;
  ASSERT_EQ(expected.cols(), got.cols()) << what;
  EXPECT_LE((expected - got).norm(), kRelTol * expected.norm()) << what;
}

inline void expect_same_sub_models(const LocomotionModel& one,
                                   const LocomotionModel& other,
                                   const std::string& where) {
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    const SubModel &a = one.models[k], &b = other.models[k];
    const std::string who = std::string(to_string(static_cast<SubModelId>(k))) + " (" + where + ")";
    expect_close(a.model.A, b.model.A, who + ": A");
    expect_close(a.model.B, b.model.B, who + ": B");
    expect_close(a.model.C, b.model.C, who + ": C");
    expect_close(a.model.D, b.model.D, who + ": D");
    expect_close(a.singular_values, b.singular_values, who + ": singular values");
    expect_close(a.operating_point.y_mean, b.operating_point.y_mean, who + ": y_mean");
    ASSERT_EQ(a.x0.size(), b.x0.size()) << who;
    for (std::size_t j = 0; j < a.x0.size(); ++j) expect_close(a.x0[j], b.x0[j], who + ": x0");
    EXPECT_EQ(a.block_rows, b.block_rows) << who;
    EXPECT_EQ(a.principal_outputs, b.principal_outputs) << who;
    EXPECT_EQ(a.status, b.status) << who;
    EXPECT_EQ(a.message, b.message) << who;
  }
  expect_close(
      one.turn_gain, other.turn_gain, "the turn response, fitted after PS (" + where + ")");
}

}  // namespace locoid::test
