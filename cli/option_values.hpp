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

/// "auto" gives 0; otherwise an integer >= 2.
Eigen::Index parse_block_rows(const std::string& value, const std::string& option);

/// The option parsers: the spellings of each enum's table (reference/enum_names.hpp), whose
/// to_string is their inverse; anything else throws "<option>: expected one of ..., got '...'".
BdMethod parse_bd_method(const std::string& value);  ///< --bd: "ls" or "eq11"
X0Method parse_x0_method(const std::string& value);  ///< --x0: "ls" or "eq16"
OrderRule parse_order_rule(
    const std::string& value);  ///< "noise-floor", "largest-gap" or "validation"
RFactorStrategy parse_rfactor(const std::string& value);    ///< "qr", "stream", "gram", "auto"
StabilityMethod parse_stability(const std::string& value);  ///< "auto", "none", "lmi", "cg", "pad"
synthetic::InputKind parse_input_kind(const std::string& value);  ///< "white", "prbs", ...

/// --chunk-samples (identify, score): throws unless it is a positive number of samples.
void check_chunk_samples(Eigen::Index chunk_samples);

/// Throws std::invalid_argument("<option>: expected <what>, got <value>") unless `ok`.
void require(bool ok, const std::string& option, const std::string& what, const std::string& got);

}  // namespace locoid::cli
