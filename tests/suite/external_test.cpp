#include "suite/implementations/external.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/io/hdf5_files.hpp"
#include "suite/implementations/subprocess.hpp"

namespace locoid::suite {
namespace {

TEST(ShellQuote, SurvivesQuotesSpacesAndDollars) {
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's $HOME; rm"), "'it'\\''s $HOME; rm'");
}

TEST(ExpandCommand, QuotesPathsAndKeepsOtherBraces) {
  EXPECT_EQ(expand_command("run {dataset} {model} {order} {block_rows} ${X} {other}",
                           "/tmp/my data.h5",
                           "/tmp/m.h5",
                           4,
                           8),
            "run '/tmp/my data.h5' '/tmp/m.h5' 4 8 ${X} {other}");
}

TEST(ParseImplementationSpec, NeedsANameAndTheFilePlaceholders) {
  const ImplementationSpec spec = parse_implementation_spec("mine=python3 x.py {dataset} {model}");
  EXPECT_EQ(spec.name, "mine");
  EXPECT_EQ(spec.command, "python3 x.py {dataset} {model}");
  EXPECT_THROW(parse_implementation_spec("python3 x.py {dataset} {model}"), std::invalid_argument);
  EXPECT_THROW(parse_implementation_spec("=x {dataset} {model}"), std::invalid_argument);
  EXPECT_THROW(parse_implementation_spec("my impl=x {dataset} {model}"), std::invalid_argument);
  EXPECT_THROW(parse_implementation_spec("slicot=x {dataset} {model}"), std::invalid_argument);
  EXPECT_THROW(parse_implementation_spec("mine=x {dataset}"), std::invalid_argument);
}

TEST(RunShellCommand, ReportsExitStatusSignalsAndTimeouts) {
  const CommandOutcome ok = run_shell_command("exit 0", 10, "/dev/null");
  EXPECT_TRUE(ok.succeeded());
  const CommandOutcome status = run_shell_command("exit 3", 10, "/dev/null");
  EXPECT_EQ(status.exit_code, 3);
  EXPECT_EQ(describe(status, 10), "exited with status 3");
  const CommandOutcome killed = run_shell_command("kill -SEGV $$", 10, "/dev/null");
  EXPECT_EQ(killed.signal, 11);
  // The whole process group goes, the sleeping grandchild included.
  const CommandOutcome slow = run_shell_command("sleep 30 & wait", 0.2, "/dev/null");
  EXPECT_TRUE(slow.timed_out);
  EXPECT_LT(slow.seconds, 5);
  EXPECT_NE(describe(slow, 0.2).find("timed out after 0.2 s"), std::string::npos);
  EXPECT_NE(
      describe(run_shell_command("no-such-program-xyz", 10, "/dev/null"), 10).find("not found"),
      std::string::npos);
}

namespace fs = std::filesystem;

/// A fresh directory under the system's temp dir for one test.
fs::path fresh_dir(const std::string& name) {
  std::string pattern = (fs::temp_directory_path() / ("locoid-external-test-" + name + "-XXXXXX"));
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp " + pattern);
  return pattern;
}

std::vector<Experiment> one_experiment() {
  Experiment e;
  e.u = Eigen::MatrixXd::Random(1, 40);
  e.y = Eigen::MatrixXd::Random(1, 40);
  return {e};
}

IdentifyOptions block_rows(Eigen::Index s) {
  IdentifyOptions o;
  o.block_rows = s;
  return o;
}

// A model file's own status, message and seconds are what the suite keeps; the command's wall
// time is recorded beside them.
TEST(ExternalImplementation, KeepsTheModelFilesStatusMessageAndSeconds) {
  const fs::path dir = fresh_dir("status");
  io::ModelFile file;
  file.model.A = Eigen::MatrixXd::Constant(1, 1, 0.5);
  file.model.B = Eigen::MatrixXd::Ones(1, 1);
  file.model.C = Eigen::MatrixXd::Ones(1, 1);
  file.model.D = Eigen::MatrixXd::Zero(1, 1);
  file.implementation = "peer";
  file.seconds = 0.25;
  file.attributes = {{"status", std::string("ill-conditioned")},
                     {"message", std::string("peer: cond 3e13")}};
  io::write_model(dir / "given.h5", file);
  const Implementation peer = external_implementation(
      {"peer", "cp " + shell_quote((dir / "given.h5").string()) + " {model} # {dataset}"}, 60);
  const Identification out = peer.identify(one_experiment(), block_rows(2));
  EXPECT_EQ(out.status, "ill-conditioned");
  EXPECT_EQ(out.status_source, "model_file");
  EXPECT_EQ(out.message, "peer: cond 3e13");
  EXPECT_EQ(out.seconds, 0.25);
  EXPECT_EQ(out.seconds_source, "model_file");
  ASSERT_TRUE(out.wall_seconds.has_value());
  EXPECT_GE(*out.wall_seconds, 0);

  // Without a status attribute the command's success is all there is: "success", source "none".
  file.attributes.clear();
  io::write_model(dir / "given.h5", file);
  const Identification plain = peer.identify(one_experiment(), block_rows(2));
  EXPECT_EQ(plain.status, "success");
  EXPECT_EQ(plain.status_source, "none");
  EXPECT_TRUE(plain.stage_seconds.empty());  // no stage reported: none invented (0 before)
  EXPECT_EQ(plain.singular_values_of, kPoMoespSingularValues);
  EXPECT_EQ(plain.method, "");

  // The documented seconds_<stage> attributes are the run's stage times, the others absent;
  // singular_values_of and method are kept.
  file.attributes = {{"seconds_svd", 0.0125},
                     {"seconds_total", std::int64_t{2}},
                     {"singular_values_of", std::string("era-hankel")},
                     {"method", std::string("ERA")}};
  io::write_model(dir / "given.h5", file);
  const Identification timed = peer.identify(one_experiment(), block_rows(2));
  EXPECT_EQ(timed.stage_seconds, (StageSeconds{{"svd", 0.0125}, {"total", 2.0}}));
  EXPECT_EQ(timed.singular_values_of, "era-hankel");
  EXPECT_EQ(timed.method, "ERA");

  // A stage time that is no number >= 0 fails the run, naming the attribute.
  file.attributes = {{"seconds_svd", std::string("fast")}};
  io::write_model(dir / "given.h5", file);
  try {
    peer.identify(one_experiment(), block_rows(2));
    ADD_FAILURE() << "a string seconds_svd was accepted";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("seconds_svd: expected seconds, a finite number >= 0, "
                                         "found the string 'fast'"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// --keep-failed: a failed run's directory stays with its dataset and log, and the error carries
// the command that reruns it; without it, the message says that the files are gone.
TEST(ExternalImplementation, KeepsAFailedRunsFilesAndTheCommandThatRerunsIt) {
  const fs::path keep = fresh_dir("keep");
  const Implementation failing = external_implementation(
      {"failing", "echo giving up >&2; exit 4 # {dataset} {model}"}, 60, keep);
  try {
    failing.identify(one_experiment(), block_rows(2));
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_FALSE(e.timed_out);
    ASSERT_FALSE(e.kept_dir.empty());
    EXPECT_EQ(fs::path(e.kept_dir).parent_path(), keep);
    EXPECT_TRUE(fs::exists(fs::path(e.kept_dir) / "dataset.h5"));
    EXPECT_TRUE(fs::exists(fs::path(e.kept_dir) / "log"));
    EXPECT_NE(e.rerun_command.find(shell_quote((fs::path(e.kept_dir) / "dataset.h5").string())),
              std::string::npos)
        << e.rerun_command;
    EXPECT_EQ(run_shell_command(e.rerun_command, 60, "/dev/null").exit_code, 4);  // reruns it
    EXPECT_NE(std::string(e.what()).find("exited with status 4: giving up"), std::string::npos)
        << e.what();
  }
  const Implementation forgetting =
      external_implementation({"forgetting", "exit 4 # {dataset} {model}"}, 60);
  try {
    forgetting.identify(one_experiment(), block_rows(2));
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_TRUE(e.kept_dir.empty());
    EXPECT_TRUE(e.rerun_command.empty());
    EXPECT_NE(std::string(e.what()).find("--keep-failed DIR keeps them"), std::string::npos);
  }
  fs::remove_all(keep);
}

}  // namespace
}  // namespace locoid::suite
