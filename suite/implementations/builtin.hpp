/// @file
/// The implementations built into `locoid suite`: `reference` (locoid::identify) and `slicot`
/// (SLICOT's IB01AD/IB01BD/IB01CD, peers/slicot).
#pragma once

#include "suite/case.hpp"

namespace locoid::suite {

/// An identification as a built-in gives it: the result's own status and message, its stage
/// timer's total as the identification time (source "implementation").
Identification builtin_identification(IdentifyResult result);

Implementation reference_implementation();

/// SLICOT with ALG = Q: options.order (0: IB01AD's largest-gap estimate) and options.block_rows
/// (0: the reference's default) are honoured, nothing else. A SLICOT failure throws (the suite
/// records that case as failed for `slicot`).
Implementation slicot_implementation();

}  // namespace locoid::suite
