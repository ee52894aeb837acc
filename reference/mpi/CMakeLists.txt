# locoid_mpi: identify()'s Communicator over MPI (`mpirun -np P locoid identify`, docs/scale.md).
# Built only with LOCOID_MPI (top-level CMakeLists.txt); the identification core (locoid_ident)
# never sees MPI. Only MPI's C API is used: the deprecated C++ bindings are kept out of mpi.h.
locoid_add_library(mpi
  SOURCES
    mpi_communicator.cpp
  PUBLIC locoid::ident
  PRIVATE MPI::MPI_CXX)
target_compile_definitions(locoid_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
