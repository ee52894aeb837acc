#include "suite/implementations/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "suite/elapsed.hpp"

namespace locoid::suite {
namespace {

using Clock = std::chrono::steady_clock;

/// Waits for `pid` until `deadline`; true when it ended (status filled).
bool wait_until(pid_t pid, Clock::time_point deadline, int& status) {
  auto pause = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return true;
    if (done < 0 && errno != EINTR) return true;  // no such child any more
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(20));  // short commands stay fast
  }
}

}  // namespace

CommandOutcome run_shell_command(const std::string& command,
                                 double timeout_seconds,
                                 const std::filesystem::path& log_file) {
  int log = -1;
  if (!log_file.empty()) {
    log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0)
      throw std::runtime_error(log_file.string() +
                               ": cannot open the command's log: " + std::strerror(errno));
  }
  const auto start = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    if (log >= 0) ::close(log);
    throw std::runtime_error(std::string("cannot start /bin/sh: fork failed: ") +
                             std::strerror(error));
  }
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    ::setpgid(0, 0);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    if (log >= 0) {
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
    }
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);  // as the shell reports a command it cannot run
  }
  ::setpgid(pid, pid);  // also here, so that the group exists before any kill below
  if (log >= 0) ::close(log);

  CommandOutcome outcome;
  int status = 0;
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(timeout_seconds));
  if (!wait_until(pid, deadline, status)) {
    outcome.timed_out = true;
    ::kill(-pid, SIGTERM);
    if (!wait_until(pid, Clock::now() + std::chrono::seconds(1), status)) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
  }
  ::kill(-pid, SIGKILL);  // whatever the shell left running in the background
  outcome.seconds = seconds_since(start);
  if (!outcome.timed_out) {
    if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
  }
  return outcome;
}

std::string describe(const CommandOutcome& o, double timeout_seconds) {
  if (o.timed_out) {
    char text[64];
    std::snprintf(text, sizeof text, "timed out after %g s (killed)", timeout_seconds);
    return text;
  }
  if (o.signal != 0)
    return "was killed by signal " + std::to_string(o.signal) + " (" + ::strsignal(o.signal) + ")";
  if (o.exit_code == 126 || o.exit_code == 127)  // POSIX sh: not executable / not found
    return "exited with status " + std::to_string(o.exit_code) +
           " (the shell could not run the program: not found or not executable)";
  if (o.exit_code > 128 && o.exit_code < 128 + NSIG)  // sh reports a killed child as 128 + signal
    return "exited with status " + std::to_string(o.exit_code) +
           " (the program was killed by signal " + std::to_string(o.exit_code - 128) + ", " +
           ::strsignal(o.exit_code - 128) + ")";
  if (o.exit_code != 0) return "exited with status " + std::to_string(o.exit_code);
  return "succeeded";
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace locoid::suite
