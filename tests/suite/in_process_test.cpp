#include "suite/implementations/in_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "synthetic/random_system.hpp"

namespace locoid::suite {
namespace {

/// Two noise-free experiments of a 2-state system with one input and one output.
std::vector<Experiment> experiments() {
  synthetic::SystemSpec system{.n = 2, .m = 1, .p = 1};
  synthetic::ExperimentSpec spec{.experiments = 2, .samples_min = 100, .samples_max = 100};
  return synthetic::random_problem(3, system, spec).experiments;
}

io::ModelFile zero_model(Eigen::Index n, Eigen::Index m, Eigen::Index p) {
  io::ModelFile file;
  file.model = {Eigen::MatrixXd::Zero(n, n),
                Eigen::MatrixXd::Zero(n, m),
                Eigen::MatrixXd::Zero(p, n),
                Eigen::MatrixXd::Zero(p, m)};
  return file;
}

IdentifyOptions order(Eigen::Index n) {
  IdentifyOptions o;
  o.order = n;
  return o;
}

TEST(InProcessImplementation, PassesOrderAndBlockRowsAndKeepsItsStatus) {
  Eigen::Index got_order = -1, got_s = -1;
  const Implementation i = in_process_implementation(
      "mine",
      [&](std::span<const Experiment> e, Eigen::Index n, Eigen::Index s) {
        got_order = n;
        got_s = s;
        io::ModelFile file = zero_model(2, e.front().u.rows(), e.front().y.rows());
        file.attributes["status"] = std::string("converged");
        file.attributes["message"] = std::string("in 3 iterations");
        return file;
      },
      10);
  const std::vector<Experiment> data = experiments();
  const Identification id = i.identify(data, order(2));
  EXPECT_EQ(got_order, 2);
  EXPECT_EQ(got_s, block_rows_default(data, 2));  // s = 2n when the case leaves it open
  EXPECT_EQ(id.status, "converged");
  EXPECT_EQ(id.status_source, "implementation");
  EXPECT_EQ(id.message, "in 3 iterations");
  EXPECT_FALSE(id.seconds.has_value());  // the suite's wall time around the call is the time
  EXPECT_EQ(id.result.model.states(), 2);
  EXPECT_TRUE(i.command.empty());
}

TEST(InProcessImplementation, AWrongModelOrAnExceptionFailsTheRunSayingWhy) {
  const std::vector<Experiment> data = experiments();
  const Implementation wrong_shape = in_process_implementation(
      "mine",
      [](std::span<const Experiment>, Eigen::Index, Eigen::Index) { return zero_model(2, 3, 1); },
      10);
  try {
    wrong_shape.identify(data, order(2));
    FAIL() << "a B of the wrong shape was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mine: B is 2 x 3, expected 2 x 1"), std::string::npos)
        << e.what();
  }
  const Implementation wrong_order = in_process_implementation(
      "mine",
      [](std::span<const Experiment>, Eigen::Index, Eigen::Index) { return zero_model(3, 1, 1); },
      10);
  EXPECT_THROW(wrong_order.identify(data, order(2)), std::runtime_error);
  const Implementation throws = in_process_implementation(
      "mine",
      [](std::span<const Experiment>, Eigen::Index, Eigen::Index) -> io::ModelFile {
        throw std::runtime_error("raised ValueError: no");
      },
      10);
  try {
    throws.identify(data, order(2));
    FAIL() << "the exception was lost";
  } catch (const RunError& e) {
    FAIL() << "an exception before the limit is not a timeout: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "mine: raised ValueError: no");
  }
}

TEST(InProcessImplementation, ACallPastTheLimitIsATimeoutNamingIt) {
  const Implementation slow = in_process_implementation(
      "slow",
      [](std::span<const Experiment> e, Eigen::Index n, Eigen::Index) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return zero_model(n, e.front().u.rows(), e.front().y.rows());
      },
      0.01);
  try {
    slow.identify(experiments(), order(2));
    FAIL() << "a call of 50 ms passed a limit of 10 ms";
  } catch (const RunError& e) {
    EXPECT_TRUE(e.timed_out);
    EXPECT_NE(std::string(e.what()).find("past the limit of 0.01 s per run"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace locoid::suite
