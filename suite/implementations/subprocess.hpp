/// @file
/// Runs a shell command under a time limit (external implementations, the report renderer).
#pragma once

#include <filesystem>
#include <string>

namespace locoid::suite {

/// How a command ended.
struct CommandOutcome {
  bool timed_out = false;
  int exit_code = -1;  ///< when it exited normally
  int signal = 0;      ///< when a signal ended it
  double seconds = 0;  ///< wall time

  bool succeeded() const { return !timed_out && signal == 0 && exit_code == 0; }
};

/// Runs `/bin/sh -c command` (fork/exec) in its own process group with stdin from /dev/null.
/// Its stdout and stderr go to `log_file` (created or truncated) or, when that is empty, to this
/// process's own. After `timeout_seconds` the whole group gets SIGTERM, then SIGKILL one second
/// later. Throws std::runtime_error if the log file cannot be opened or the process cannot be
/// started.
CommandOutcome run_shell_command(const std::string& command,
                                 double timeout_seconds,
                                 const std::filesystem::path& log_file);

/// "exited with status 3", "was killed by signal 11 (Segmentation fault)", "exited with status
/// 139 (the program was killed by signal 11, ...)" (the shell's report of a killed child),
/// "timed out after 60 s (killed)", or "succeeded".
std::string describe(const CommandOutcome& outcome, double timeout_seconds);

/// `text` in single quotes for /bin/sh, embedded single quotes as '\''. Makes file names
/// with spaces, quotes, $ or ; safe to paste into a command.
std::string shell_quote(const std::string& text);

}  // namespace locoid::suite
