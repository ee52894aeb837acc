#include "suite/implementations/external.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "reference/io/hdf5_files.hpp"
#include "suite/implementations/foreign_model.hpp"
#include "suite/implementations/subprocess.hpp"

namespace locoid::suite {
namespace {

namespace fs = std::filesystem;

/// A fresh private directory for one identification: under the system's temp dir, removed with
/// everything in it; or, with --keep-failed, under that directory, where keep() leaves it.
class RunDir {
 public:
  RunDir(const fs::path& parent, const std::string& name) {
    std::string pattern = (parent / ("locoid-suite-" + name + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error(pattern +
                               ": cannot create a directory for the run: " + std::strerror(errno));
    path_ = pattern;
  }
  ~RunDir() {
    if (kept_) return;
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;
  const fs::path& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  fs::path path_;
  bool kept_ = false;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The last non-empty line of a command's output, for the one-line failure message.
std::string last_line(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \n\r\t");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

}  // namespace

std::string expand_command(const std::string& command_template,
                           const std::string& dataset,
                           const std::string& model,
                           long order,
                           long block_rows) {
  const std::pair<std::string, std::string> values[] = {
      {"{dataset}", shell_quote(dataset)},
      {"{model}", shell_quote(model)},
      {"{order}", std::to_string(order)},
      {"{block_rows}", std::to_string(block_rows)}};
  std::string out;
  for (std::size_t at = 0; at < command_template.size();) {
    bool replaced = false;
    for (const auto& [key, value] : values)
      if (command_template.compare(at, key.size(), key) == 0) {
        out += value;
        at += key.size();
        replaced = true;
        break;
      }
    if (!replaced) out += command_template[at++];
  }
  return out;
}

void check_implementation_name(const std::string& name, const std::string& form) {
  if (name.empty()) throw std::invalid_argument("--impl: an implementation needs a name" + form);
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw std::invalid_argument("--impl: name '" + name +
                                  "' may hold only letters, digits, '_', '-' and '.'" + form);
  if (name == "reference" || name == "slicot" || name == "slicot-moesp" || name == "slicot-n4sid")
    throw std::invalid_argument("--impl: '" + name +
                                "' is a built-in implementation; choose another name" + form);
}

ImplementationSpec parse_implementation_spec(const std::string& text) {
  const std::string form =
      " (expected NAME=COMMAND, e.g. mine='python3 mine.py {dataset} {model} {order} "
      "{block_rows}')";
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument("--impl '" + text + "': no NAME= in front of the command" + form);
  ImplementationSpec spec{text.substr(0, equals), text.substr(equals + 1)};
  check_implementation_name(spec.name, form);
  for (const char* needed : {"{dataset}", "{model}"})
    if (spec.command.find(needed) == std::string::npos)
      throw std::invalid_argument("--impl " + spec.name + ": the command has no " + needed +
                                  " placeholder" + form);
  return spec;
}

Implementation external_implementation(const ImplementationSpec& spec,
                                       double timeout_seconds,
                                       const std::filesystem::path& keep_failed) {
  auto log = std::make_shared<std::string>();
  Implementation i;
  i.name = spec.name;
  i.command = spec.command;
  i.identify = [spec, timeout_seconds, keep_failed, log](std::span<const Experiment> experiments,
                                                         const IdentifyOptions& options) {
    if (experiments.empty()) throw std::invalid_argument(spec.name + ": no experiments");
    const Eigen::Index s = options.block_rows > 0 ? options.block_rows
                                                  : block_rows_default(experiments, options.order);
    RunDir dir(keep_failed.empty() ? fs::temp_directory_path() : keep_failed, spec.name);
    const fs::path dataset = dir.path() / "dataset.h5", model = dir.path() / "model.h5";
    io::DatasetFile data;
    data.experiments.assign(experiments.begin(), experiments.end());
    io::write_dataset(dataset, data);

    const std::string command =
        expand_command(spec.command, dataset.string(), model.string(), options.order, s);
    const CommandOutcome outcome = run_shell_command(command, timeout_seconds, dir.path() / "log");
    const std::string output = read_text(dir.path() / "log");
    *log += output;
    constexpr std::size_t kKeep = 64 * 1024;  // the tail is what explains a failure
    if (log->size() > kKeep) log->erase(0, log->size() - kKeep);

    // Every way the command can fail ends here: with --keep-failed its directory stays, and the
    // message says how to rerun it; without, that the files are gone.
    auto fail = [&](const std::string& what) -> RunError {
      if (keep_failed.empty())
        return RunError(what + " (its files are removed; --keep-failed DIR keeps them)",
                        outcome.timed_out,
                        "",
                        "");
      dir.keep();
      return RunError(what + " (kept in " + dir.path().string() + ")",
                      outcome.timed_out,
                      command,
                      dir.path().string());
    };
    const std::string who = spec.name + " (" + command + ")";
    if (!outcome.succeeded()) {
      const std::string line = last_line(output);
      throw fail(who + " " + describe(outcome, timeout_seconds) +
                 (outcome.timed_out ? ", the limit of --impl-timeout" : "") +
                 (line.empty() ? "" : ": " + line));
    }
    if (!fs::exists(model))
      throw fail(who + " exited with status 0 but wrote no model file at {model}");
    io::ModelFile file;
    try {
      file = io::read_model(model);
    } catch (const std::exception& e) {
      throw fail(spec.name + ": invalid model file: " + e.what());
    }
    Identification out;
    try {
      out = foreign_identification(file, experiments, options.order, s, spec.name + ": model file");
    } catch (const std::exception& e) {
      throw fail(e.what());
    }
    out.seconds = file.seconds;  // the format requires it: the implementation's own time
    out.seconds_source = "model_file";
    out.wall_seconds = outcome.seconds;  // the whole command, interpreter start-up included
    return out;
  };
  i.take_stderr = [log] {
    std::string text;
    text.swap(*log);
    return text;
  };
  return i;
}

}  // namespace locoid::suite
