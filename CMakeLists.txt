cmake_minimum_required(VERSION 3.25)
project(locoid VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LOCOID_SANITIZE "Build with ASan+UBSan" OFF)
option(LOCOID_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(LOCOID_BENCHMARKS "Build the Google Benchmark suite" ON)
option(LOCOID_TESTS "Build the tests (GoogleTest, rapidcheck; off for `pip install .`)" ON)
# Unity builds (CMake's batches of 8 files per target): each Eigen expression is instantiated and
# optimized once per batch instead of once per file. A clean Release build on 2 cores: 5.8 min
# against 9.5-10.6 (README.md, "Benchmarks, CI"). Off under a compiler launcher (ccache), where
# one edited file would recompile its whole batch. -DCMAKE_UNITY_BUILD=OFF builds file by file.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(locoid_unity_default OFF)
else()
  set(locoid_unity_default ON)
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ${locoid_unity_default})
endif()
# Precompiled headers (Eigen, the STL, and GoogleTest and rapidcheck for the tests, once per
# target): off by default, since the unity batches already parse them once per batch. Measured
# on the 2-core CI machine kind, clean trees, `ninja -j2`: Release (GCC) 326 s and 4.2 GB with
# them against 270 s and 0.1 GB without (each of 23 targets wrote a 114-171 MB header image);
# the clang ASan+UBSan build 354 s and 1.6 GB against 353 s and 0.7 GB. They still help a
# file-by-file build (-DCMAKE_UNITY_BUILD=OFF: 22 % less CPU on 56 files, README.md).
option(LOCOID_PRECOMPILED_HEADERS "Precompile Eigen, the STL and the test frameworks per target"
       OFF)
# Every dependency is a Debian package; nothing is downloaded (scripts/bootstrap.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # Eigen3::Eigen
set(BLA_VENDOR OpenBLAS)
find_package(LAPACK REQUIRED)  # LAPACK::LAPACK -> libopenblas
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)  # no CMake config in Debian
find_package(HDF5 REQUIRED COMPONENTS C)  # hdf5::hdf5
if(LOCOID_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
endif()
if(LOCOID_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Open MPI (Debian libopenmpi-dev) for `mpirun -np P locoid identify` (docs/scale.md); optional:
# without it the build has no MPI target and identify runs as one process.
find_package(MPI COMPONENTS CXX)
option(LOCOID_MPI "Build the MPI communicator of identify (mpirun -np P locoid identify)"
       ${MPI_CXX_FOUND})
if(LOCOID_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "LOCOID_MPI is ON but CMake found no MPI for C++ (hint: apt-get install "
                      "libopenmpi-dev openmpi-bin, or configure with -DLOCOID_MPI=OFF)")
endif()

add_library(locoid_warnings INTERFACE)
target_compile_options(locoid_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# GCC 12's -Wuse-after-free fires inside Eigen's aligned_free after inlining (a known false
# positive, GCC PR 106075-style: the flow analysis does not see the resize that reallocates).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(locoid_warnings INTERFACE -Wno-use-after-free)
endif()
if(LOCOID_SANITIZE)
  target_compile_options(locoid_warnings INTERFACE -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(locoid_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Every target links locoid_warnings, so the headers nearly every file includes are precompiled here.
if(LOCOID_PRECOMPILED_HEADERS)
  target_link_libraries(locoid_warnings INTERFACE Eigen3::Eigen)
  target_precompile_headers(locoid_warnings INTERFACE <Eigen/Dense> <algorithm> <cmath> <cstddef>
                            <functional> <map> <memory> <optional> <stdexcept> <string> <vector>)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(LocoidLibrary)
include(LocoidHdf5)  # locoid_hdf5: static HDF5 for executables
include(LocoidPython)  # LOCOID_PYTHON, the interpreter and pybind11 for python/

if(LOCOID_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(reference)
add_subdirectory(synthetic)
add_subdirectory(metrics)
add_subdirectory(peers)
add_subdirectory(suite)
add_subdirectory(app)  # the commands as typed requests and results (cli/ and python/ call it)
add_subdirectory(cli)
add_subdirectory(python)  # the Python package, option LOCOID_PYTHON (python/CMakeLists.txt)
if(LOCOID_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(LOCOID_TESTS)
  add_subdirectory(tests)
endif()
if(LOCOID_FUZZ)
  add_subdirectory(fuzz)
endif()

# Install (docs/install.md): the command, the libraries of the package (one name per library:
# locoid_install_library installs it with its headers), the CMake package, and the .deb (CPack).
include(LocoidInstall)
set(locoid_package_libraries rotation ident skeleton io locomotion reference synthetic metrics
                             slicot suite app)
if(LOCOID_MPI)
  list(APPEND locoid_package_libraries mpi)
endif()
foreach(library ${locoid_package_libraries})
  locoid_install_library(${library})
endforeach()
locoid_install_package()
install(TARGETS locoid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(PROGRAMS scripts/fetch_data.sh DESTINATION ${CMAKE_INSTALL_BINDIR}
        RENAME locoid-fetch-data COMPONENT runtime)
install(FILES scripts/data_manifest.txt DESTINATION ${CMAKE_INSTALL_DATADIR}/locoid
        COMPONENT runtime)
# The report renderer, which `locoid suite` finds beside the installed command
# (suite/report_renderer.cpp).
install(DIRECTORY reports/ DESTINATION ${CMAKE_INSTALL_DATADIR}/locoid/reports COMPONENT runtime
        FILES_MATCHING PATTERN "*.py" PATTERN "*.js"
        PATTERN "baseline" EXCLUDE PATTERN "bench" EXCLUDE PATTERN "__pycache__" EXCLUDE)
include(LocoidPackage)
