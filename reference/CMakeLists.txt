# One library target per folder (../shared/DESIGN.md section 3).
add_subdirectory(rotation)
add_subdirectory(ident)
add_subdirectory(skeleton)
add_subdirectory(io)
add_subdirectory(locomotion)
if(LOCOID_MPI)
  add_subdirectory(mpi)  # identify()'s communicator over MPI (needs Open MPI)
endif()
