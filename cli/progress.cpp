#include "cli/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <utility>

namespace locoid::cli {
namespace {

// Redraws closer together than this only cost time (a read of 65536 samples takes ~1 ms).
constexpr std::chrono::milliseconds kRedrawInterval{100};
constexpr double kEstimateAfterSeconds = 0.5;

std::string format_count(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

}  // namespace

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string format_duration(double seconds) {
  char text[48];
  if (!(seconds >= 0)) seconds = 0;
  if (seconds < 10)
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  else if (seconds < 60)
    std::snprintf(text, sizeof text, "%.0f s", std::floor(seconds));
  else if (seconds < 3600)
    std::snprintf(text,
                  sizeof text,
                  "%d min %02d s",
                  static_cast<int>(seconds / 60),
                  static_cast<int>(std::fmod(seconds, 60)));
  else
    std::snprintf(text,
                  sizeof text,
                  "%d h %02d min",
                  static_cast<int>(seconds / 3600),
                  static_cast<int>(std::fmod(seconds, 3600) / 60));
  return text;
}

TerminalProgress::TerminalProgress(std::string command, bool enabled, std::FILE* out)
    : command_(std::move(command)), enabled_(enabled), out_(out) {}

TerminalProgress::~TerminalProgress() {
  if (enabled_ && open_line_) {
    std::fputs("\r\033[K", out_);  // carriage return, erase to the end of the line
    std::fflush(out_);
  }
}

void TerminalProgress::update(double done,
                              double total,
                              const std::string& unit,
                              const std::string& stage,
                              const std::string& detail) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  const Clock::time_point now = Clock::now();
  if (std::string key = stage + '\n' + unit; key != stage_) {
    stage_ = std::move(key);
    stage_start_ = now;
    stage_finished_ = false;
  } else if (stage_finished_ || (done < total && now - last_draw_ < kRedrawInterval)) {
    return;  // the final line of this stage is already there, or a redraw would come too soon
  }
  last_draw_ = now;
  const bool finished = done >= total;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double in_stage = std::chrono::duration<double>(now - stage_start_).count();
  std::string line = command_ + ": " + (stage.empty() ? "" : stage + ": ") + format_count(done) +
                     " of " + format_count(total) + " " + unit;
  if (!detail.empty()) line += " (" + detail + ")";
  line += ", " + format_duration(elapsed);
  // A rate from the first moments of a stage says little (start-up, the first read).
  if (!finished && in_stage >= kEstimateAfterSeconds && done > 0)
    line += ", about " + format_duration((total - done) * in_stage / done) + " left" +
            (stage.empty() ? "" : " in " + stage);
  std::fprintf(out_, "\r\033[K%s%s", line.c_str(), finished ? "\n" : "");
  std::fflush(out_);
  open_line_ = !finished;
  stage_finished_ = finished;
}

}  // namespace locoid::cli
