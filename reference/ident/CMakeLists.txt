# locoid_ident: Hankel data, R factor, PO-MOESP, order, B/D/x0, stability. Eigen + LAPACKE + CSDP
# (no I/O).
find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(CSDP_LIBRARY sdp REQUIRED)  # Debian libsdp-dev; needs BLAS/LAPACK

add_library(locoid_ident
  hankel.cpp
  hankel_gram.cpp
  huge_pages.cpp
  identify.cpp
  experiment_checks.cpp
  identify_checks.cpp
  initial_state.cpp
  input_matrices.cpp
  lapack.cpp
  least_squares.cpp
  order_selection.cpp
  output_gram.cpp
  output_regressor.cpp
  r_factor.cpp
  sdp_solver.cpp
  stability.cpp
  state_space.cpp
)
add_library(locoid::ident ALIAS locoid_ident)
target_include_directories(locoid_ident PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(locoid_ident SYSTEM PRIVATE ${CSDP_INCLUDE_DIR})
target_compile_features(locoid_ident PUBLIC cxx_std_20)
target_link_libraries(locoid_ident
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::LAPACKE ${CSDP_LIBRARY} LAPACK::LAPACK Threads::Threads locoid_warnings)
