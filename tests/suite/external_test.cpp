#include "suite/implementations/external.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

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

}  // namespace
}  // namespace locoid::suite
