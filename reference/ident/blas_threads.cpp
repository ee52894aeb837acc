#include "reference/ident/blas_threads.hpp"

#include <cstdlib>

// OpenBLAS's own API (CMake links OpenBLAS as LAPACK::LAPACK). Declared here rather than taken
// from cblas.h, which Debian's alternatives may point at another BLAS's header.
extern "C" {
void openblas_set_num_threads(int threads);
int openblas_get_num_threads(void);
}

namespace locoid {

int blas_threads() { return openblas_get_num_threads(); }

void use_one_blas_thread_unless_chosen() {
  const bool chosen = std::getenv("OPENBLAS_NUM_THREADS") || std::getenv("GOTO_NUM_THREADS") ||
                      std::getenv("OMP_NUM_THREADS");
  if (!chosen) openblas_set_num_threads(1);
}

}  // namespace locoid
