/// @file
/// The model file's attribute contract: what `locoid identify` writes on /model besides the
/// matrices (order, block_rows, status, message, condition_*, seconds_*, rfactor*, stability*,
/// rho_*, residual_*, fit_*, and the options asked for). docs/file_formats.md lists every name.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "reference/ident/identify.hpp"
#include "reference/io/hdf5_files.hpp"

namespace locoid::io {

/// The stages of the `seconds_<stage>` attributes, in the pipeline's order, "total" last.
inline constexpr std::array<const char*, 8> kStageNames = {
    "hankel", "rfactor", "svd", "ac", "bd", "x0", "stability", "total"};

/// (stage, seconds) for each of kStageNames, from the reference's stage timer.
std::vector<std::pair<std::string, double>> stage_seconds(const StageTimes& t);

/// The `seconds_<stage>` attributes that `attributes` (a model file's /model) holds, by stage name
/// (kStageNames); a stage without one is left out, since another implementation may time only
/// some stages or none. Throws std::runtime_error naming the attribute when one is not a finite
/// number >= 0.
std::map<std::string, double> read_stage_seconds(const Attributes& attributes);

/// The model file of one reference run: model, x0s, singular values, operating point and the
/// attributes above. Enum-valued attributes use the command line's spellings.
/// Throws std::runtime_error if the model or an x0 is not finite.
ModelFile make_model_file(const IdentifyResult& result,
                          const IdentifyOptions& options,
                          double wall_seconds);

}  // namespace locoid::io
