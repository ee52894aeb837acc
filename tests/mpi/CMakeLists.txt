# tests/mpi: `mpirun --oversubscribe -np P locoid identify` (and `locoid learn`) against one process (only with
# LOCOID_MPI). The reduction logic itself is tested without MPI in
# tests/reference/ident/communicator_test.cpp (ranks as threads).
add_executable(mpi_tests mpi_commands_test.cpp)
target_link_libraries(mpi_tests PRIVATE locoid::io locoid::metrics locoid_test_support)
target_compile_definitions(mpi_tests PRIVATE LOCOID_EXE="$<TARGET_FILE:locoid>"
                                             MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(mpi_tests locoid)
# One ctest entry (the six cases start mpirun 7 times, several seconds in all). CI runs as root,
# which Open MPI refuses unless told; one BLAS thread per rank on 2 cores. Under ASan, Open MPI
# 4.1's own allocations at MPI_Finalize are reported as leaks from its unloaded plugins (no module
# name to suppress them by; tried on Debian 12 with a 3-rank reduce/bcast/send program), so leak
# detection is off for these processes only; the identify code they run is leak-checked by the
# thread-rank tests in tests/reference/ident, and every other ASan/UBSan check stays on.
add_test(NAME mpi.commands COMMAND mpi_tests)
set_tests_properties(mpi.commands PROPERTIES TIMEOUT 300 ENVIRONMENT
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OPENBLAS_NUM_THREADS=1;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
