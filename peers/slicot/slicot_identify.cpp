#include "peers/slicot/slicot_identify.hpp"

#include <stdexcept>
#include <string>

namespace locoid::slicot {

IdentifyResult slicot_identify(std::span<const Experiment> experiments,
                               Eigen::Index order,
                               Eigen::Index block_rows,
                               SlicotMethod method) {
  if (experiments.empty()) throw std::invalid_argument("slicot: no experiments");
  const Eigen::Index s = block_rows > 0 ? block_rows : block_rows_default(experiments, order);
  const SlicotResult r = slicot_ib01(experiments, order, s, SlicotAlgorithm::kQr, method);
  if (!r.ok())
    throw std::runtime_error(std::string("SLICOT (IB01BD METH = ") + to_string(method) +
                             ") failed (n = " + std::to_string(order) +
                             ", s = " + std::to_string(s) + "): " + r.message);
  IdentifyResult result;
  result.model = r.model;
  result.x0 = r.x0;
  result.singular_values = r.singular_values;
  result.order = r.order;
  result.block_rows = s;
  result.seconds.rfactor = r.rfactor_seconds;
  result.seconds.ac = r.system_seconds;
  result.seconds.x0 = r.x0_seconds;
  result.seconds.total = r.rfactor_seconds + r.system_seconds + r.x0_seconds;
  return result;
}

}  // namespace locoid::slicot
