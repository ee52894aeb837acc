# SLICOT's IB01AD/IB01BD/IB01CD (Debian libslicot-dev: Fortran, no header, no CMake config).
# Used by the benchmarks (timing) and by the suite's built-in `slicot` implementation.
find_library(SLICOT_LIBRARY slicot REQUIRED)

add_library(locoid_slicot STATIC slicot_ib01.cpp slicot_identify.cpp)
add_library(locoid::slicot ALIAS locoid_slicot)
target_include_directories(locoid_slicot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(locoid_slicot
  PUBLIC locoid::ident
  PRIVATE ${SLICOT_LIBRARY} LAPACK::LAPACK locoid_warnings)
