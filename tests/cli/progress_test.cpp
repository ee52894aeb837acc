// cli/progress: what the progress line says (done of total, elapsed, the estimate once a stage
// has run half a second), that a completed stage's line is kept and a pending one erased, and
// that nothing is written when it is not enabled (stderr not a terminal).

#include "cli/progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace locoid::cli {
namespace {

// What a TerminalProgress wrote, through an in-memory FILE.
class Captured {
 public:
  Captured() : file_(open_memstream(&buffer_, &size_)) {}
  ~Captured() {
    std::fclose(file_);
    std::free(buffer_);
  }
  Captured(const Captured&) = delete;
  Captured& operator=(const Captured&) = delete;
  std::FILE* file() { return file_; }
  std::string text() {
    std::fflush(file_);
    return std::string(buffer_, size_);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* file_;
};

TEST(TerminalProgress, DrawsDoneOfTotalAndKeepsTheLineOfACompletedStage) {
  Captured out;
  {
    TerminalProgress progress("locoid suite", true, out.file());
    progress.update(0, 2, "cases", {}, "exactness/n1 on reference");
    EXPECT_EQ(out.text(), "\r\033[Klocoid suite: 0 of 2 cases (exactness/n1 on reference), 0.0 s");
    progress.update(2, 2, "cases");
    EXPECT_EQ(out.text().substr(out.text().rfind('\r')),
              "\r\033[Klocoid suite: 2 of 2 cases, 0.0 s\n");
    const std::size_t size = out.text().size();
    progress.update(2, 2, "cases");  // the stage's final line is there already
    EXPECT_EQ(out.text().size(), size);
  }
  EXPECT_EQ(out.text().back(), '\n');  // nothing pending: nothing to erase
}

TEST(TerminalProgress, EstimatesWhatIsLeftOnceTheStageHasRunHalfASecond) {
  Captured out;
  TerminalProgress progress("locoid identify", true, out.file());
  progress.update(1, 4, "samples", "pass 1");
  EXPECT_EQ(out.text().find("left"), std::string::npos);  // no rate yet
  // A sleep, not a timing: the estimate is shown only after 0.5 s of the stage.
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  progress.update(2, 4, "samples", "pass 1");
  const std::string line = out.text().substr(out.text().rfind('\r'));
  EXPECT_EQ(line.find("\r\033[Klocoid identify: pass 1: 2 of 4 samples, "), 0u) << line;
  EXPECT_NE(line.find(" s left in pass 1"), std::string::npos) << line;
  // A new stage starts its own estimate.
  progress.update(1, 4, "samples", "pass 2");
  EXPECT_EQ(out.text().substr(out.text().rfind('\r')).find("left"), std::string::npos);
}

TEST(TerminalProgress, ErasesALineLeftMidStage) {
  Captured out;
  { TerminalProgress("locoid learn", true, out.file()).update(3, 7, "sub-models"); }
  EXPECT_EQ(out.text().substr(out.text().rfind('\r')), "\r\033[K");
}

TEST(TerminalProgress, WritesNothingWhenNotEnabled) {
  Captured out;
  {
    TerminalProgress progress("locoid suite", false, out.file());
    progress.update(0, 2, "cases");
    progress.update(2, 2, "cases");
  }
  EXPECT_EQ(out.text(), "");
}

TEST(FormatDuration, ReadsAsAPersonSaysIt) {
  EXPECT_EQ(format_duration(0.04), "0.0 s");
  EXPECT_EQ(format_duration(9.94), "9.9 s");
  EXPECT_EQ(format_duration(42.7), "42 s");
  EXPECT_EQ(format_duration(245), "4 min 05 s");
  EXPECT_EQ(format_duration(3720), "1 h 02 min");
}

}  // namespace
}  // namespace locoid::cli
