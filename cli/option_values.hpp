/// @file
/// Parsing of the option values that CLI11 takes as strings, with one-line messages that say what
/// was expected and what was given. Every function throws std::invalid_argument on bad input.
#pragma once

#include <Eigen/Core>
#include <string>

#include "reference/ident/identify.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::cli {

/// "auto" gives 0 (identify chooses); otherwise a positive integer. `option` names the flag.
Eigen::Index parse_order(const std::string& value, const std::string& option);

/// "auto" gives 0; otherwise a positive integer.
Eigen::Index parse_block_rows(const std::string& value, const std::string& option);

/// "ls" or "eq11".
BdMethod parse_bd_method(const std::string& value);

/// "ls" or "eq16".
X0Method parse_x0_method(const std::string& value);

/// "noise-floor" or "largest-gap".
OrderRule parse_order_rule(const std::string& value);

/// "qr", "stream", "gram" or "auto".
RFactorStrategy parse_rfactor(const std::string& value);

/// "auto", "none", "lmi", "cg" or "pad".
StabilityMethod parse_stability(const std::string& value);

/// "white", "prbs", "multisine" or "lowpass".
synthetic::InputKind parse_input_kind(const std::string& value);

/// The command-line spelling of each value, the inverse of the parsers above.
const char* option_name(BdMethod method);
const char* option_name(X0Method method);
const char* option_name(OrderRule rule);
const char* option_name(RFactorStrategy strategy);
const char* option_name(StabilityMethod method);
const char* option_name(synthetic::InputKind kind);

/// Throws std::invalid_argument("<option>: expected <what>, got <value>") unless `ok`.
void require(bool ok, const std::string& option, const std::string& what, const std::string& got);

}  // namespace locoid::cli
