# One library target per folder (../shared/DESIGN.md section 3).
add_subdirectory(rotation)
add_subdirectory(ident)
add_subdirectory(skeleton)
add_subdirectory(io)
add_subdirectory(locomotion)
if(LOCOID_MPI)
  add_subdirectory(mpi)  # identify()'s communicator over MPI (needs Open MPI)
endif()

# locoid::reference: the whole reference implementation in one target, for a consumer of the
# installed package (examples/consumer) that wants identify(), the readers and the motion model.
add_library(locoid_reference INTERFACE)
add_library(locoid::reference ALIAS locoid_reference)
target_link_libraries(locoid_reference INTERFACE locoid::ident locoid::io locoid::skeleton
                                                 locoid::rotation locoid::locomotion)
if(LOCOID_MPI)
  target_link_libraries(locoid_reference INTERFACE locoid::mpi)
endif()
