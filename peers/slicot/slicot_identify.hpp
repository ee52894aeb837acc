/// @file
/// The suite's built-in SLICOT implementations: SLICOT's IB01 routines (slicot_ib01.hpp, ALG = Q)
/// behind the reference's result type, so that they are scored exactly like locoid::identify.
#pragma once

#include <Eigen/Core>
#include <span>

#include "peers/slicot/slicot_ib01.hpp"
#include "reference/ident/identify.hpp"

namespace locoid::slicot {

/// SLICOT's `method` with order n (0: IB01AD's largest-gap estimate) and s block rows (0: the
/// reference's default, block_rows_default). Fills model, x0 (IB01CD, one per experiment), singular
/// values, order, block_rows and the stage times (rfactor: IB01AD, ac: IB01BD, which gives A, C, B
/// and D together, x0: IB01CD). Throws std::runtime_error naming the routine and its INFO when
/// SLICOT fails (an illegal argument, a rank-deficient or non-convergent step), and
/// std::invalid_argument on unusable data (see slicot_moesp). Not thread safe.
IdentifyResult slicot_identify(std::span<const Experiment> experiments,
                               Eigen::Index order,
                               Eigen::Index block_rows,
                               SlicotMethod method);

}  // namespace locoid::slicot
