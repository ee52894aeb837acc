# locoid_hdf5: the HDF5 C library for every locoid target that calls it (locoid_io, its tests,
# the fuzzers). An executable links Debian's static archive (libhdf5.a, from the same
# libhdf5-dev); a shared object, the Python module, links libhdf5.so, since the archive is not
# position independent.
#
# Why: libhdf5.so needs 24 more shared libraries for its S3 driver (libcurl, GnuTLS, OpenSSL,
# Kerberos, LDAP, ...), which locoid never calls. Loading and relocating them was half of every
# command's start-up: `locoid --version` took 26 ms of CPU with them and 14 without (farm-bench,
# 40 runs; docs/scale.md, "From a file, the whole process"). From the archive the linker takes only
# the objects locoid calls, so the S3 driver and its libraries stay out.
#
# LOCOID_STATIC_HDF5=OFF links libhdf5.so everywhere. The installed CMake package always gives
# its consumers hdf5::hdf5 (the build-tree choice is not exported).
get_filename_component(_locoid_hdf5_dir "${HDF5_C_LIBRARY_hdf5}" DIRECTORY)
find_file(LOCOID_HDF5_ARCHIVE libhdf5.a PATHS "${_locoid_hdf5_dir}" NO_DEFAULT_PATH)
if(LOCOID_HDF5_ARCHIVE)
  set(_locoid_static_default ON)
else()
  set(_locoid_static_default OFF)
endif()
option(LOCOID_STATIC_HDF5 "Link executables with the static HDF5 archive (faster start-up)"
       ${_locoid_static_default})
if(LOCOID_STATIC_HDF5 AND NOT LOCOID_HDF5_ARCHIVE)
  message(FATAL_ERROR "LOCOID_STATIC_HDF5 is ON but there is no libhdf5.a beside "
                      "${HDF5_C_LIBRARY_hdf5} (hint: apt-get install libhdf5-dev, or configure "
                      "with -DLOCOID_STATIC_HDF5=OFF)")
endif()

add_library(locoid_hdf5 INTERFACE)
if(LOCOID_STATIC_HDF5)
  # The archive's own dependencies, as h5cc -show lists them without the S3 driver's.
  set(_exe "$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>")
  target_include_directories(locoid_hdf5 SYSTEM INTERFACE
                             $<TARGET_PROPERTY:hdf5::hdf5,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(locoid_hdf5 INTERFACE
                             $<TARGET_PROPERTY:hdf5::hdf5,INTERFACE_COMPILE_DEFINITIONS>)
  target_link_libraries(locoid_hdf5 INTERFACE
    "$<$<NOT:${_exe}>:hdf5::hdf5>"
    "$<${_exe}:${LOCOID_HDF5_ARCHIVE}>"
    "$<${_exe}:sz>" "$<${_exe}:z>" "$<${_exe}:m>" "$<${_exe}:dl>"
    "$<${_exe}:Threads::Threads>")
else()
  target_link_libraries(locoid_hdf5 INTERFACE hdf5::hdf5)
endif()
