/// @file
/// Several experiments laid end to end as one record: what a single-dataset method is fed, and
/// the comparison that shows why multi-dataset PO-MOESP keeps the experiments apart.
#pragma once

#include <span>

#include "reference/ident/state_space.hpp"

namespace locoid {

/// One record holding the samples of every experiment in order (all must share m and p; the
/// windows that straddle a boundary mix two initial states, which is the point of comparing).
Experiment concatenate(std::span<const Experiment> experiments);

}  // namespace locoid
