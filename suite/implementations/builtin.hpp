/// @file
/// The implementations built into `locoid suite`: `reference` (locoid::identify) and SLICOT's
/// IB01AD/IB01BD/IB01CD (peers/slicot) as `slicot`, `slicot-moesp` and `slicot-n4sid`.
#pragma once

#include <vector>

#include "suite/case.hpp"

namespace locoid::suite {

/// An identification as a built-in gives it: the result's own status and message, its stage
/// timer's total as the identification time (source "implementation").
Identification builtin_identification(IdentifyResult result);

Implementation reference_implementation();

/// SLICOT with ALG = Q, one implementation per IB01BD METH: `slicot` (METH = C, SLICOT's
/// published settings: A, C by MOESP, B, D by N4SID), `slicot-moesp` (METH = M) and
/// `slicot-n4sid` (METH = N), in that order. options.order (0: IB01AD's largest-gap estimate)
/// and options.block_rows (0: the reference's default) are honoured, nothing else. A SLICOT
/// failure throws (the suite records that case as failed for that implementation).
std::vector<Implementation> slicot_implementations();

}  // namespace locoid::suite
