// Properties of the `locoid` executable itself: `identify`, `score`, `learn` and `walk` over random
// option combinations (values inside their ranges and just outside them) on small valid and
// invalid files end in exactly one of two ways. Exit 0 with the output written and nothing on
// stderr but warnings and summaries, or exit 1 or 2 with exactly one `locoid: error: ` line
// and no output file. A signal, exit 3 (an internal error), a sanitizer report or a second error
// line fails. The files are made once per run by `locoid synth`; cases are few (kCases below, at
// most RC_PARAMS's max_success) because each one is a process, and the ASan build runs them too.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;  ///< -1 when the process ended by a signal or was killed at the time limit
  int signal = 0;
  std::vector<std::string> stderr_lines;
};

// A case slower than this is a hang (the slowest, learn under ASan, takes seconds).
constexpr auto kTimeLimit = std::chrono::seconds(120);

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Runs `locoid args...` in `dir` with stdout discarded and stderr captured.
Outcome run_locoid(const fs::path& dir, const std::vector<std::string>& args) {
  const fs::path err = dir / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(
      &actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_text{LOCOID_EXECUTABLE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const fs::path previous = fs::current_path();
  fs::current_path(dir);  // relative file names are the fixture's
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  fs::current_path(previous);
  posix_spawn_file_actions_destroy(&actions);
  Outcome out;
  if (spawned != 0) {
    out.stderr_lines = {"posix_spawn failed: " + std::to_string(spawned)};
    return out;
  }
  const auto deadline = std::chrono::steady_clock::now() + kTimeLimit;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      out.stderr_lines = {"killed after the time limit"};
      return out;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  out.stderr_lines = lines_of(err);
  return out;
}

std::string describe(const std::vector<std::string>& args, const Outcome& o) {
  std::ostringstream text;
  text << "locoid";
  for (const std::string& a : args) text << " '" << a << "'";
  text << " -> exit " << o.exit_code << ", signal " << o.signal << ", stderr:";
  for (const std::string& line : o.stderr_lines) text << "\n  " << line;
  return text.str();
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

// The property every case must have (see the file comment); `output` is the file asked for
// (empty for score, which prints its JSON).
void check_outcome(const fs::path& dir,
                   const std::vector<std::string>& args,
                   const fs::path& output) {
  const Outcome o = run_locoid(dir, args);
  const bool written = output.empty() || fs::exists(dir / output);
  if (!output.empty()) fs::remove(dir / output);
  bool stray_temporary = false;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    stray_temporary =
        stray_temporary || e.path().filename().string().find(".tmp") != std::string::npos;
  RC_ASSERT_FALSE(stray_temporary);
  if (o.exit_code == 0) {
    // Success may print a summary (learn) and warnings, but never a sanitizer's or an internal
    // error's report.
    for (const std::string& line : o.stderr_lines)
      if (line.find("runtime error") != std::string::npos ||
          line.find("Sanitizer") != std::string::npos ||
          line.find("internal error") != std::string::npos)
        RC_FAIL("a sanitizer or internal-error report on success: " + describe(args, o));
    if (!written) RC_FAIL("exit 0 without " + output.string() + ": " + describe(args, o));
    RC_CLASSIFY(true, "success");
    return;
  }
  if (o.exit_code != 1 && o.exit_code != 2) RC_FAIL("not exit 0, 1 or 2: " + describe(args, o));
  if (o.stderr_lines.size() != 1 || !starts_with(o.stderr_lines.front(), "locoid: error: "))
    RC_FAIL("not one 'locoid: error:' line: " + describe(args, o));
  if (!output.empty() && written)
    RC_FAIL("an error left " + output.string() + " behind: " + describe(args, o));
  RC_CLASSIFY(true, "error " + std::to_string(o.exit_code));
}

/// One option and the values tried: inside the range and at its ends (`valid`), and just outside
/// it (`invalid`). No values at all: a flag.
struct OptionValues {
  std::string flag;
  std::vector<std::string> valid, invalid;
};

// Uniform in [lo, hi) at every test: rapidcheck scales inRange by the test's size, which starts
// at 0, and would make the first cases all pick the first value.
int uniform(int lo, int hi) { return *rc::gen::resize(100, rc::gen::inRange(lo, hi)); }

const std::string& element(const std::vector<std::string>& values) {
  return values[static_cast<std::size_t>(uniform(0, static_cast<int>(values.size())))];
}

// One of `valid` five times in six, else one of `invalid` (when there are any): most cases then
// reach the work behind the checks instead of stopping at the first bad value.
std::string pick(const std::vector<std::string>& valid, const std::vector<std::string>& invalid) {
  if (!invalid.empty() && uniform(0, 6) == 0) return element(invalid);
  return element(valid);
}

// Each option is given with probability 1/3, with a value drawn by pick().
std::vector<std::string> random_options(const std::vector<OptionValues>& options) {
  std::vector<std::string> args;
  for (const OptionValues& o : options) {
    if (uniform(0, 3) != 0) continue;
    args.push_back(o.flag);
    if (o.valid.empty()) continue;
    // "A B" stands for an option with two values (--pelvis-window).
    std::istringstream words(pick(o.valid, o.invalid));
    for (std::string w; words >> w;) args.push_back(w);
  }
  return args;
}

/// The files every property draws from, made once: a small dataset with inputs and one without,
/// a model of the first, a short procedural walk, the locomotion model learned from it, a path,
/// and files that are broken in one way each.
class Files {
 public:
  static const Files& get() {
    static const Files files;
    return files;
  }
  fs::path dir;
  bool walk_model_ok = false;  ///< learn succeeded on the walk (it needs nothing else)

 private:
  Files() {
    dir = fs::temp_directory_path() / ("locoid-option-props-" + std::to_string(getpid()));
    fs::create_directories(dir);
    make({"synth",
          "lti",
          "--states",
          "2",
          "--inputs",
          "1",
          "--outputs",
          "2",
          "--experiments",
          "2",
          "--samples",
          "150",
          "--snr",
          "30",
          "--seed",
          "3",
          "-o",
          "io.h5"});
    make({"synth",
          "lti",
          "--states",
          "2",
          "--inputs",
          "0",
          "--outputs",
          "2",
          "--experiments",
          "1",
          "--samples",
          "200",
          "--seed",
          "4",
          "-o",
          "y_only.h5"});
    make({"identify", "io.h5", "--order", "2", "-o", "model.h5"});
    // 25 m and a turn: long enough for all seven identifications at small orders (the default
    // 5 m walk is not); learn's default orders are left to the learn property.
    std::ofstream(dir / "line.json") << R"({"segments": [{"line": {"length": 25.0}}, )"
                                     << R"({"arc": {"radius": 3.0, "angle_deg": 90}}]})" << '\n';
    make({"synth", "walk", "--path", "line.json", "--fps", "30", "--seed", "1", "-o", "walk.bvh"});
    walk_model_ok =
        run_locoid(dir, {"learn", "walk.bvh", "-o", "walk_model.h5", "--orders", "4,4,4,4,4,4,4"})
            .exit_code == 0;
    std::ofstream(dir / "bad_path.json") << R"({"segments": [{"line": {"length": -1}}]})" << '\n';
    std::ofstream(dir / "not_hdf5.h5") << "this is not an HDF5 file\n";
    std::ofstream(dir / "truncated.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
    std::ofstream(dir / "empty.h5");
  }
  ~Files() { fs::remove_all(dir); }
  void make(const std::vector<std::string>& args) const {
    const Outcome o = run_locoid(dir, args);
    if (o.exit_code != 0) throw std::runtime_error("fixture: " + describe(args, o));
  }
};

// rapidcheck's check with at most `cases` cases (the seed and the rest from RC_PARAMS): learn
// costs a second or more per successful case, identify a few milliseconds.
template <typename Property>
void check_cases(const Property& property, int cases) {
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = std::min(params.maxSuccess, cases);
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(test->test_suite_name()) + "/" + test->name();
  metadata.description = test->name();
  const rc::detail::TestResult result =
      rc::detail::checkProperty(rc::detail::toProperty(property), metadata, params);
  std::ostringstream message;
  rc::detail::printResultMessage(result, message);
  if (result.is<rc::detail::SuccessResult>())
    std::cout << message.str() << '\n';
  else
    FAIL() << message.str();
}

const std::vector<std::string> kDatasets{"io.h5", "y_only.h5"};
const std::vector<std::string> kNotDatasets{"model.h5", "not_hdf5.h5", "empty.h5", "missing.h5"};

TEST(CommandOptions, IdentifyEndsInASuccessOrOneErrorLine) {
  check_cases(
      [] {
        const Files& f = Files::get();
        std::vector<std::string> args{"identify", pick(kDatasets, kNotDatasets), "-o", "out.h5"};
        const std::vector<std::string> options = random_options({
            {"--order", {"auto", "1", "2", "3", "19"}, {"0", "-1", "x"}},
            {"--block-rows", {"auto", "2", "3", "5", "20", "1000"}, {"1", "0", "-2"}},
            {"--order-rule", {"noise-floor", "largest-gap", "validation"}, {"gap"}},
            {"--bd", {"ls", "eq11"}, {"lsq"}},
            {"--x0", {"ls", "eq16"}, {"zero"}},
            {"--rfactor", {"qr", "stream", "gram", "auto"}, {"svd"}},
            {"--stability", {"auto", "none", "lmi", "cg", "pad"}, {"yes"}},
            {"--stability-margin", {"0", "0.001", "0.5", "0.999"}, {"1", "-0.01", "nan"}},
            {"--threads", {"1", "2", "256"}, {"0", "257", "-1"}},
            {"--chunk-samples", {"1", "7", "100000"}, {"0", "-5"}},
            {"--no-feedthrough", {}, {}},
            {"--remove-mean", {}, {}},
        });
        args.insert(args.end(), options.begin(), options.end());
        check_outcome(f.dir, args, "out.h5");
      },
      40);
}

TEST(CommandOptions, ScoreEndsInASuccessOrOneErrorLine) {
  check_cases(
      [] {
        const Files& f = Files::get();
        std::vector<std::string> args{
            "score", pick(kDatasets, kNotDatasets), pick({"model.h5"}, kNotDatasets)};
        const std::vector<std::string> options =
            random_options({{"--chunk-samples", {"1", "50", "100000"}, {"0", "-1", "many"}}});
        args.insert(args.end(), options.begin(), options.end());
        check_outcome(f.dir, args, "");
      },
      15);
}

TEST(CommandOptions, LearnEndsInASuccessOrOneErrorLine) {
  check_cases(
      [] {
        const Files& f = Files::get();
        std::vector<std::string> args{
            "learn", pick({"walk.bvh"}, {"truncated.bvh", "missing.bvh"}), "-o", "learned.h5"};
        const std::vector<std::string> options = random_options({
            {"--orders", {"4,4,4,4,4,4,4", "2,3,4,3,2,2,2"}, {"0,4,4,4,4,4,4", "4,4", "a,b"}},
            {"--block-rows", {"0", "8", "8,8,8,8,8,8,8"}, {"1", "-3", "8,8"}},
            {"--fps", {"0", "30", "24"}, {"-1", "1e6", "nan"}},
            {"--state-memory", {"0.15", "1"}, {"0", "-1", "inf"}},
        });
        args.insert(args.end(), options.begin(), options.end());
        check_outcome(f.dir, args, "learned.h5");
      },
      6);
}

TEST(CommandOptions, WalkEndsInASuccessOrOneErrorLine) {
  check_cases(
      [] {
        const Files& f = Files::get();
        RC_PRE(f.walk_model_ok);
        std::vector<std::string> args{
            "walk", pick({"walk_model.h5"}, {"model.h5", "missing.h5"}), "-o", "walked.bvh"};
        // Exactly one source of the pelvis trajectory, as walk needs, but for the invalid picks.
        if (uniform(0, 3) != 0) {
          args.push_back("--path");
          args.push_back(pick({"line.json"}, {"bad_path.json", "missing.json", "not_hdf5.h5"}));
        } else {
          args.push_back("--pelvis-from");
          args.push_back(pick({"walk.bvh"}, {"truncated.bvh"}));
        }
        const std::vector<std::string> options = random_options({
            {"--pelvis-window", {"0 1", "1 3"}, {"2 1", "-1 2", "0 1000"}},
            {"--start-pose", {"walk.bvh"}, {"truncated.bvh"}},
            {"--speed", {"1.2", "0.5", "0"}, {"-1", "100", "nan"}},
            {"--fps", {"30", "60", "0"}, {"-30", "1e7"}},
            {"--no-foot-lock", {}, {}},
        });
        args.insert(args.end(), options.begin(), options.end());
        check_outcome(f.dir, args, "walked.bvh");
      },
      12);
}

TEST(CommandOptions, TheWalkFixtureLearns) {
  // Without a learned model the walk property tests only preconditions: say so loudly.
  EXPECT_TRUE(Files::get().walk_model_ok) << "locoid learn failed on the procedural walk";
}

}  // namespace
