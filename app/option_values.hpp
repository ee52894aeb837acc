/// @file
/// The spellings of option values that both front ends accept (the `locoid` flags, the Python
/// keywords): "auto" or a positive count, the enum names, a frame rate. Every function throws
/// std::invalid_argument with a one-line message naming the flag, what was expected and what was
/// given, so that a flag and its keyword fail alike.
#pragma once

#include <Eigen/Core>
#include <string>

#include "reference/ident/identify.hpp"
#include "synthetic/random_system.hpp"

namespace locoid::app {

/// "auto" gives 0 (identify chooses); otherwise a positive integer. `option` names the flag.
Eigen::Index parse_order(const std::string& value, const std::string& option);

/// "auto" gives 0; otherwise an integer >= 2.
Eigen::Index parse_block_rows(const std::string& value, const std::string& option);

/// A count given as a number (the Python keyword's int): itself when positive, else the message
/// of parse_order for its spelling.
Eigen::Index positive_count(long long value, const std::string& option);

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

/// The frame time of a frame rate flag (`learn --fps`): 1 / fps, or 0 for fps 0 (the captures'
/// own rate). Throws unless fps is finite and >= 0.
double frame_time_of_rate(double fps, const std::string& option);

/// Throws std::invalid_argument("<option>: expected <what>, got <value>") unless `ok`.
void require(bool ok, const std::string& option, const std::string& what, const std::string& got);

}  // namespace locoid::app
