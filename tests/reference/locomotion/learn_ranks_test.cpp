// learn_locomotion on P ranks (threads of one process, tests/reference/ident/thread_ranks.hpp)
// against one process: every rank returns the one-process model, and an identification that
// fails on one rank fails on all with its message. tests/mpi runs `mpirun locoid learn`.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "reference/locomotion/learn.hpp"
#include "reference/locomotion/sub_model_exchange.hpp"
#include "tests/reference/ident/thread_ranks.hpp"
#include "tests/reference/locomotion/expect_same_model.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

TEST(LearnOnRanks, EveryRankReturnsTheOneProcessModel) {
  const std::vector<Capture> captures = test::procedural_captures(3, 11);
  const LocomotionModel one = learn_locomotion(captures, {});
  for (const int ranks : {2, 3}) {
    const std::vector<LocomotionModel> models = testing::on_ranks<LocomotionModel>(
        ranks, [&](Communicator& comm) { return learn_locomotion(captures, {}, comm); });
    for (int k = 0; k < ranks; ++k)
      test::expect_same_sub_models(
          one, models[static_cast<std::size_t>(k)], "rank " + std::to_string(k));
  }
}

// Block rows too many for the captures in PS only: the rank that identifies PS fails while another
// identifies the preprocessing model, and every rank throws PS's message (none waits for a
// sub-model that never comes).
TEST(LearnOnRanks, AFailedIdentificationFailsEveryRank) {
  const std::vector<Capture> captures = test::procedural_captures(2, 12);
  LearnOptions options;
  options.block_rows[static_cast<std::size_t>(SubModelId::kPs)] = 100000;
  std::string serial;
  try {
    learn_locomotion(captures, options);
  } catch (const std::invalid_argument& e) {
    serial = e.what();
  }
  ASSERT_NE(serial.find("learn: ps: "), std::string::npos) << serial;
  try {
    testing::on_ranks<int>(3, [&](Communicator& comm) {
      learn_locomotion(captures, options, comm);
      return 0;
    });
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), serial);
  }
}

TEST(SubModelExchange, DecodeInvertsEncode) {
  SubModel m;
  m.model = {Eigen::MatrixXd::Random(3, 3),
             Eigen::MatrixXd::Random(3, 2),
             Eigen::MatrixXd::Random(4, 3),
             Eigen::MatrixXd::Random(4, 2)};
  m.operating_point.u_mean = Eigen::VectorXd::Random(2);
  m.x0 = {Eigen::VectorXd::Random(3), Eigen::VectorXd::Zero(3)};
  m.singular_values = Eigen::VectorXd::LinSpaced(5, 5.0, 1.0);
  m.block_rows = 6;
  m.status = "stability_enforced";
  m.message = "rho 1.02 -> 0.8 (\xc3\xa9)";
  const SubModel back = decode_sub_model(encode_sub_model(m));
  EXPECT_EQ(back.model.A, m.model.A);
  EXPECT_EQ(back.model.D, m.model.D);
  EXPECT_EQ(back.operating_point.u_mean, m.operating_point.u_mean);
  EXPECT_EQ(back.operating_point.y_mean.size(), 0);
  ASSERT_EQ(back.x0.size(), 2u);
  EXPECT_EQ(back.x0[0], m.x0[0]);
  EXPECT_EQ(back.singular_values, m.singular_values);
  EXPECT_EQ(back.block_rows, 6);
  EXPECT_EQ(back.status, m.status);
  EXPECT_EQ(back.message, m.message);
  std::vector<double> cut = encode_sub_model(m);
  cut.pop_back();
  EXPECT_THROW(decode_sub_model(cut), std::logic_error);
}

}  // namespace
}  // namespace locoid
