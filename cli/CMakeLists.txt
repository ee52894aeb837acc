# The `locoid` command: main.cpp and one thin file per command (flags -> app/ request -> printing;
# the work is in locoid_app, app/). Everything but main.cpp is a library so tests can link it.
add_library(locoid_cli STATIC
  synth_command.cpp
  identify_command.cpp
  mpi_launch.cpp
  score_command.cpp
  suite_command.cpp
  bvh_command.cpp
  learn_command.cpp
  walk_command.cpp
  eval_command.cpp
  view_command.cpp
  progress.cpp
)
locoid_library_usage(locoid_cli)
# CLI11 is header-only in Debian (/usr/include/CLI), without a CMake config in some versions.
if(TARGET CLI11::CLI11)
  target_link_libraries(locoid_cli PUBLIC CLI11::CLI11)
endif()
target_link_libraries(locoid_cli
  PUBLIC locoid::app
  PRIVATE locoid_warnings)
# `mpirun -np P locoid identify` splits the work between ranks only in a build with MPI.
if(LOCOID_MPI)
  target_link_libraries(locoid_cli PUBLIC locoid::mpi)
  target_compile_definitions(locoid_cli PRIVATE LOCOID_HAVE_MPI=1)
endif()

add_executable(locoid main.cpp)
target_link_libraries(locoid PRIVATE locoid_cli locoid_warnings)
