#include "cli/option_values.hpp"

#include <charconv>
#include <stdexcept>

namespace locoid::cli {
namespace {

Eigen::Index parse_positive_or_auto(const std::string& value, const std::string& option) {
  if (value == "auto") return 0;
  long long parsed = 0;
  const char* end = value.data() + value.size();
  const auto [ptr, error] = std::from_chars(value.data(), end, parsed);
  require(error == std::errc() && ptr == end && parsed > 0,
          option,
          "a positive integer or 'auto'",
          "'" + value + "'");
  return static_cast<Eigen::Index>(parsed);
}

[[noreturn]] void bad_choice(const std::string& option,
                             const std::string& choices,
                             const std::string& value) {
  throw std::invalid_argument(option + ": expected one of " + choices + ", got '" + value + "'");
}

}  // namespace

void require(bool ok, const std::string& option, const std::string& what, const std::string& got) {
  if (!ok) throw std::invalid_argument(option + ": expected " + what + ", got " + got);
}

Eigen::Index parse_order(const std::string& value, const std::string& option) {
  return parse_positive_or_auto(value, option);
}

Eigen::Index parse_block_rows(const std::string& value, const std::string& option) {
  return parse_positive_or_auto(value, option);
}

BdMethod parse_bd_method(const std::string& value) {
  if (value == "ls") return BdMethod::kJointLeastSquares;
  if (value == "eq11") return BdMethod::kEq11;
  bad_choice("--bd", "ls, eq11", value);
}

X0Method parse_x0_method(const std::string& value) {
  if (value == "ls") return X0Method::kLeastSquares;
  if (value == "eq16") return X0Method::kEq16;
  bad_choice("--x0", "ls, eq16", value);
}

OrderRule parse_order_rule(const std::string& value) {
  if (value == "noise-floor") return OrderRule::kNoiseFloor;
  if (value == "largest-gap") return OrderRule::kLargestGap;
  bad_choice("--order-rule", "noise-floor, largest-gap", value);
}

RFactorStrategy parse_rfactor(const std::string& value) {
  for (RFactorStrategy strategy : {RFactorStrategy::kDenseQr,
                                   RFactorStrategy::kStream,
                                   RFactorStrategy::kGram,
                                   RFactorStrategy::kAuto})
    if (value == to_string(strategy)) return strategy;
  bad_choice("--rfactor", "qr, stream, gram, auto", value);
}

StabilityMethod parse_stability(const std::string& value) {
  for (StabilityMethod method : {StabilityMethod::kAuto,
                                 StabilityMethod::kNone,
                                 StabilityMethod::kLmi,
                                 StabilityMethod::kConstraintGeneration,
                                 StabilityMethod::kPad})
    if (value == to_string(method)) return method;
  bad_choice("--stability", "auto, none, lmi, cg, pad", value);
}

synthetic::InputKind parse_input_kind(const std::string& value) {
  using synthetic::InputKind;
  if (value == "white") return InputKind::kWhiteGaussian;
  if (value == "prbs") return InputKind::kPrbs;
  if (value == "multisine") return InputKind::kMultisine;
  if (value == "lowpass") return InputKind::kLowPass;
  bad_choice("--input", "white, prbs, multisine, lowpass", value);
}

const char* option_name(BdMethod method) { return method == BdMethod::kEq11 ? "eq11" : "ls"; }

const char* option_name(X0Method method) { return method == X0Method::kEq16 ? "eq16" : "ls"; }

const char* option_name(OrderRule rule) {
  return rule == OrderRule::kLargestGap ? "largest-gap" : "noise-floor";
}

const char* option_name(RFactorStrategy strategy) { return to_string(strategy); }

const char* option_name(StabilityMethod method) { return to_string(method); }

const char* option_name(synthetic::InputKind kind) {
  using synthetic::InputKind;
  switch (kind) {
    case InputKind::kWhiteGaussian:
      return "white";
    case InputKind::kPrbs:
      return "prbs";
    case InputKind::kMultisine:
      return "multisine";
    case InputKind::kLowPass:
      return "lowpass";
  }
  return "unknown";
}

}  // namespace locoid::cli
