# locoid_ident: Hankel data, R factor, PO-MOESP, order, B/D/x0, stability. Eigen + LAPACKE + CSDP
# (no I/O).
find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(CSDP_LIBRARY sdp REQUIRED)  # Debian libsdp-dev; needs BLAS/LAPACK

locoid_add_library(ident
  SOURCES
    blas_threads.cpp
    hankel.cpp
    hankel_gram.cpp
    huge_pages.cpp
    communicator.cpp
    concatenate.cpp
    identify.cpp
    experiment_checks.cpp
    identify_checks.cpp
    initial_state.cpp
    input_matrices.cpp
    lapack.cpp
    detail/least_distance.cpp
    least_squares.cpp
    modal_gram.cpp
    order_selection.cpp
    order_validation.cpp
    output_gram.cpp
    output_regressor.cpp
    r_factor.cpp
    regression_sums.cpp
    sample_source.cpp
    sdp_solver.cpp
    stability.cpp
    state_space.cpp
    eigenvalues.cpp
    singular_values.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::LAPACKE ${CSDP_LIBRARY} LAPACK::LAPACK Threads::Threads)
target_include_directories(locoid_ident SYSTEM PRIVATE ${CSDP_INCLUDE_DIR})
# Compiled on its own in a unity build: OrderCandidates::State (declared in a header) is defined
# here on this file's internal stages, which GCC accepts only in the main file
# (-Wsubobject-linkage).
set_source_files_properties(identify.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
