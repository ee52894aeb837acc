/// @file
/// Progress of long work on stderr, for `locoid identify`, `learn` and `suite`: one line redrawn
/// in place while a stage runs (done of total, elapsed, an estimate of what is left), left on
/// the screen when the stage completes. Only when stderr is a terminal: piped or redirected,
/// nothing is written, so logs and the tests that count stderr lines see the same output as
/// before. The app/ and suite/ layers report through plain callbacks; the terminal is here only.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace locoid::cli {

/// isatty(STDERR_FILENO).
bool stderr_is_terminal();

/// One command's progress line. Thread-safe: identify reads samples from several threads.
class TerminalProgress {
 public:
  /// `command` prefixes every line ("locoid identify: ..."). Writes to `out` only when `enabled`
  /// (every call is a no-op otherwise).
  explicit TerminalProgress(std::string command,
                            bool enabled = stderr_is_terminal(),
                            std::FILE* out = stderr);
  /// Clears a line that was left mid-stage, so that what is printed next starts on a clean line.
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  /// `done` of `total` `unit` (e.g. "samples", "cases") of the stage named `stage` ("" for work
  /// of one stage), with `detail` (what runs now) after them. A new stage name or unit starts a
  /// new stage and restarts the estimate, which extrapolates the stage's rate so far, (total -
  /// done) * elapsed in the stage / done, once the stage has run half a second. Redrawn at most
  /// 10 times a second; the line is ended (kept on the screen) once done >= total.
  void update(double done,
              double total,
              const std::string& unit,
              const std::string& stage = {},
              const std::string& detail = {});

 private:
  using Clock = std::chrono::steady_clock;
  std::string command_;
  bool enabled_;
  std::FILE* out_;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now(), stage_start_ = start_, last_draw_ = {};
  std::string stage_;            // the current stage's name and unit
  bool open_line_ = false;       // a line without its newline is on the screen
  bool stage_finished_ = false;  // this stage's final line was printed
};

/// "12 s", "4 min 05 s", "1 h 02 min": how long, at the precision a person reads it.
std::string format_duration(double seconds);

}  // namespace locoid::cli
