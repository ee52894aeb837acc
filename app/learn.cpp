#include "app/learn.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "app/option_values.hpp"
#include "metrics/own_walk.hpp"
#include "reference/io/bvh.hpp"
#include "reference/io/locomotion_model_file.hpp"

namespace locoid::app {
namespace {

std::string join(std::span<const long long> values) {
  std::string text;
  for (const long long v : values) {
    if (!text.empty()) text += ',';
    text += std::to_string(v);
  }
  return text;
}

std::array<Eigen::Index, kSubModelCount> sub_model_values(std::span<const long long> values,
                                                          const std::string& option,
                                                          Eigen::Index min_value,
                                                          const std::string& given) {
  for (const long long v : values)
    require(
        v >= min_value, option, "comma-separated integers >= " + std::to_string(min_value), given);
  require(values.size() == kSubModelCount || values.size() == 1,
          option,
          "7 values (preprocessing, ps, s1, s2, s3, s4, s5) or one for all",
          given);
  std::array<Eigen::Index, kSubModelCount> out{};
  for (std::size_t k = 0; k < kSubModelCount; ++k)
    out[k] = static_cast<Eigen::Index>(values[values.size() == 1 ? 0 : k]);
  return out;
}

}  // namespace

std::array<Eigen::Index, kSubModelCount> sub_model_values(std::span<const long long> values,
                                                          const std::string& option,
                                                          Eigen::Index min_value) {
  return sub_model_values(values, option, min_value, join(values));
}

std::array<Eigen::Index, kSubModelCount> parse_sub_model_values(const std::string& text,
                                                                const std::string& option,
                                                                Eigen::Index min_value) {
  std::vector<long long> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    require(used == item.size() && !item.empty(),
            option,
            "comma-separated integers >= " + std::to_string(min_value),
            text);
    values.push_back(v);
  }
  return sub_model_values(values, option, min_value, text);
}

LearnResult run_learn(const LearnRequest& request) {
  SerialCommunicator one;
  return run_learn(request, one);
}

LearnResult run_learn(const LearnRequest& request, Communicator& comm) {
  const double memory = request.options.tuning.gait.state_memory_s;
  require(std::isfinite(memory) && memory > 0,
          "--state-memory",
          "a time > 0 s",
          std::to_string(memory));
  LearnOptions options = request.options;
  apply_tuning(options.tuning, request.tune, false, "learn");
  const auto& report = request.on_progress;
  const std::size_t files = request.captures.size();
  std::vector<Capture> captures;
  for (const std::string& file : request.captures) {
    if (report) report(captures.size(), files, "captures", "reading " + file);
    io::BvhFile f = io::read_bvh(file);
    captures.push_back({file, std::move(f.skeleton), std::move(f.motion)});
  }
  if (report) report(files, files, "captures", "");
  const auto identified = [&](std::size_t done, const std::string& identifying) {
    if (report)
      report(done,
             kSubModelCount,
             "sub-models",
             identifying.empty() ? "" : "identifying " + identifying);
  };
  LearnResult out{learn_locomotion(captures, options, comm, identified)};
  if (comm.root()) {
    if (const std::string w = metrics::own_walk_disagreement(out.model); !w.empty())
      out.warnings.push_back("learn: " + w +
                             " (hint: learn from more captures of this gait, or of one gait "
                             "only; docs/locomotion.md, \"The model's own walk\")");
    if (!request.output.empty()) io::write_locomotion_model(request.output, out.model);
  }
  return out;
}

}  // namespace locoid::app
