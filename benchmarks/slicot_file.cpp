/// @file
/// SLICOT on a dataset file, for timing the whole process from outside (farm-bench): the
/// yardstick of `locoid identify FILE.h5` with file reading included (docs/scale.md).
///   locoid_slicot_file FILE.h5 Q|C ORDER BLOCK_ROWS
/// reads the file as locoid does (io::read_dataset), runs IB01AD/BD/CD (METH = M, ALG = Q or C)
/// and prints the order and SLICOT's own seconds; nothing is written.
#include <cstdio>
#include <exception>
#include <string>

#include "peers/slicot/slicot_ib01.hpp"
#include "reference/io/hdf5_files.hpp"

int main(int argc, char** argv) {
  using namespace locoid;
  const std::string alg = argc == 5 ? argv[2] : "";
  if (alg != "Q" && alg != "C") {
    std::fprintf(stderr, "usage: locoid_slicot_file FILE.h5 Q|C ORDER BLOCK_ROWS\n");
    return 2;
  }
  try {
    const io::DatasetFile data = io::read_dataset(argv[1]);
    const slicot::SlicotResult r = slicot::slicot_ib01(
        data.experiments,
        std::stol(argv[3]),
        std::stol(argv[4]),
        alg == "Q" ? slicot::SlicotAlgorithm::kQr : slicot::SlicotAlgorithm::kCholesky,
        slicot::SlicotMethod::kMoesp);
    if (!r.ok()) {
      std::fprintf(stderr, "locoid_slicot_file: error: %s\n", r.message.c_str());
      return 1;
    }
    std::printf("order %ld, IB01AD %.4f s, IB01BD %.4f s, IB01CD %.4f s\n",
                static_cast<long>(r.order),
                r.rfactor_seconds,
                r.system_seconds,
                r.x0_seconds);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "locoid_slicot_file: error: %s\n", e.what());
    return 1;
  }
}
