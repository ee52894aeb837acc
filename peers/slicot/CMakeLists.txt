# SLICOT's IB01AD/IB01BD/IB01CD (Debian libslicot-dev: Fortran, no header, no CMake config).
# Used by the benchmarks (timing) and by the suite's built-in `slicot` implementation.
find_library(SLICOT_LIBRARY slicot REQUIRED)

locoid_add_library(slicot
  SOURCES slicot_ib01.cpp slicot_identify.cpp
  PUBLIC locoid::ident
  PRIVATE ${SLICOT_LIBRARY} LAPACK::LAPACK)
