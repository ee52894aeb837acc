#include "suite/implementations/external.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>
#include <vector>

#include "reference/io/hdf5_files.hpp"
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

/// A model file's own `status` or `message` (/model attribute, docs/file_formats.md) as text.
std::optional<std::string> text_attribute(const io::Attributes& attributes, const char* name) {
  const auto found = attributes.find(name);
  if (found == attributes.end()) return std::nullopt;
  return std::visit(
      [](const auto& value) -> std::string {
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
          return value;
        else
          return std::to_string(value);
      },
      found->second);
}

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

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

/// The model file against the data it was made from and the order asked for.
void check_model(const io::ModelFile& file,
                 std::span<const Experiment> experiments,
                 Eigen::Index order,
                 const std::string& who) {
  const StateSpaceModel& model = file.model;
  const Eigen::Index m = experiments.front().u.rows(), p = experiments.front().y.rows();
  const Eigen::Index n = model.states();
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(who + ": " + what +
                             " (hint: /model/A is n x n, B n x m, C p x n, D p x m, row-major, "
                             "as docs/file_formats.md says)");
  };
  if (model.B.rows() != n || model.B.cols() != m)
    fail("B is " + shape(model.B) + ", expected " + std::to_string(n) + " x " + std::to_string(m));
  if (model.C.rows() != p || model.C.cols() != n)
    fail("C is " + shape(model.C) + ", expected " + std::to_string(p) + " x " + std::to_string(n));
  if (model.D.rows() != p || model.D.cols() != m)
    fail("D is " + shape(model.D) + ", expected " + std::to_string(p) + " x " + std::to_string(m));
  if (order > 0 && n != order)
    fail("the model has order " + std::to_string(n) +
         ", the suite asked for {order} = " + std::to_string(order));
  if (!file.x0.empty() && file.x0.size() != experiments.size())
    fail("/model/x0 holds " + std::to_string(file.x0.size()) + " initial states, the dataset has " +
         std::to_string(experiments.size()) + " experiments");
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

ImplementationSpec parse_implementation_spec(const std::string& text) {
  const std::string form =
      " (expected NAME=COMMAND, e.g. mine='python3 mine.py {dataset} {model} {order} "
      "{block_rows}')";
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument("--impl '" + text + "': no NAME= in front of the command" + form);
  ImplementationSpec spec{text.substr(0, equals), text.substr(equals + 1)};
  for (char c : spec.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw std::invalid_argument("--impl: name '" + spec.name +
                                  "' may hold only letters, digits, '_', '-' and '.'" + form);
  if (spec.name == "reference" || spec.name == "slicot" || spec.name == "slicot-moesp" ||
      spec.name == "slicot-n4sid")
    throw std::invalid_argument("--impl: '" + spec.name +
                                "' is a built-in implementation; choose another name" + form);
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
    try {
      check_model(file, experiments, options.order, spec.name + ": model file");
    } catch (const std::exception& e) {
      throw fail(e.what());
    }

    Identification out;
    IdentifyResult& result = out.result;
    result.model = file.model;
    result.x0 = file.x0;
    result.singular_values = file.singular_values;
    result.operating_point = file.operating_point;
    result.order = file.model.states();
    result.block_rows = s;
    const std::optional<std::string> status = text_attribute(file.attributes, "status");
    out.status = status.value_or("success");
    out.status_source = status ? "model_file" : "none";
    out.message = text_attribute(file.attributes, "message").value_or("");
    out.seconds = file.seconds;  // the format requires it: the implementation's own time
    out.seconds_source = "model_file";
    out.wall_seconds = outcome.seconds;  // the whole command, interpreter start-up included
    result.seconds.total = file.seconds;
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
