/// @file
/// The model file's attribute contract: what `locoid identify` writes on /model besides the
/// matrices (order, block_rows, status, message, condition_*, seconds_*, rfactor*, stability*,
/// rho_*, residual_*, fit_*, and the options asked for). docs/file_formats.md lists every name.
#pragma once

#include "reference/ident/identify.hpp"
#include "reference/io/hdf5_files.hpp"

namespace locoid::io {

/// The model file of one reference run: model, x0s, singular values, operating point and the
/// attributes above. Enum-valued attributes use the command line's spellings.
/// Throws std::runtime_error if the model or an x0 is not finite.
ModelFile make_model_file(const IdentifyResult& result,
                          const IdentifyOptions& options,
                          double wall_seconds);

}  // namespace locoid::io
