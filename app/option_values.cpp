#include "app/option_values.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace locoid::app {
namespace {

constexpr const char* kCountOrAuto = "a positive integer or 'auto'";

Eigen::Index parse_positive_or_auto(const std::string& value, const std::string& option) {
  if (value == "auto") return 0;
  long long parsed = 0;
  const char* end = value.data() + value.size();
  const auto [ptr, error] = std::from_chars(value.data(), end, parsed);
  require(
      error == std::errc() && ptr == end && parsed > 0, option, kCountOrAuto, "'" + value + "'");
  return static_cast<Eigen::Index>(parsed);
}

}  // namespace

void require(bool ok, const std::string& option, const std::string& what, const std::string& got) {
  if (!ok) throw std::invalid_argument(option + ": expected " + what + ", got " + got);
}

void check_chunk_samples(Eigen::Index chunk_samples) {
  if (chunk_samples < 1)
    throw std::invalid_argument("--chunk-samples: expected a positive integer, got " +
                                std::to_string(chunk_samples) + " (hint: the default " +
                                std::to_string(kDefaultChunkSamples) + " suits most data)");
}

Eigen::Index parse_order(const std::string& value, const std::string& option) {
  return parse_positive_or_auto(value, option);
}

Eigen::Index parse_block_rows(const std::string& value, const std::string& option) {
  const Eigen::Index s = parse_positive_or_auto(value, option);
  // s = 1 leaves no past rows: the Hankel matrix needs a past and a future block.
  require(s == 0 || s >= 2, option, "an integer >= 2 or 'auto'", "'" + value + "'");
  return s;
}

Eigen::Index positive_count(long long value, const std::string& option) {
  // Appended piecewise: "'" + std::to_string(...) trips GCC 12's -Wrestrict false positive.
  std::string got = "'";
  got += std::to_string(value);
  got += '\'';
  require(value > 0, option, kCountOrAuto, got);
  return static_cast<Eigen::Index>(value);
}

double frame_time_of_rate(double fps, const std::string& option) {
  require(std::isfinite(fps) && fps >= 0, option, "a frame rate > 0", std::to_string(fps));
  return fps > 0 ? 1.0 / fps : 0.0;
}

BdMethod parse_bd_method(const std::string& value) { return parse_enum<BdMethod>(value, "--bd"); }

X0Method parse_x0_method(const std::string& value) { return parse_enum<X0Method>(value, "--x0"); }

OrderRule parse_order_rule(const std::string& value) {
  return parse_enum<OrderRule>(value, "--order-rule");
}

RFactorStrategy parse_rfactor(const std::string& value) {
  return parse_enum<RFactorStrategy>(value, "--rfactor");
}

StabilityMethod parse_stability(const std::string& value) {
  return parse_enum<StabilityMethod>(value, "--stability");
}

synthetic::InputKind parse_input_kind(const std::string& value) {
  return parse_enum<synthetic::InputKind>(value, "--input");
}

}  // namespace locoid::app
