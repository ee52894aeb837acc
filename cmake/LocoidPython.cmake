# LOCOID_PYTHON: whether to build the Python package (python/CMakeLists.txt, docs/python.md), by
# default when pybind11 (Debian's pybind11-dev) and the Python headers (python3-dev) are found.
# Debian's /usr/bin/python3 is the interpreter: it has numpy, h5py and pytest (an interpreter
# earlier on PATH, e.g. pyenv's, usually has not). -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the package is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(_locoid_python_default OFF)
if(pybind11_FOUND AND NOT LOCOID_SANITIZE)  # an ASan extension needs libasan preloaded in python
  set(_locoid_python_default ON)
endif()
# LOCOID_PYTHON was tests/reports' interpreter path before (now LOCOID_REPORTS_PYTHON): a build tree
# configured then keeps that FILEPATH in its cache; drop it so that the option takes its place.
get_property(_locoid_python_type CACHE LOCOID_PYTHON PROPERTY TYPE)
if(_locoid_python_type STREQUAL "FILEPATH")
  unset(LOCOID_PYTHON CACHE)
endif()
option(LOCOID_PYTHON "Build the locoid Python package (needs pybind11-dev, python3-dev)"
       ${_locoid_python_default})
if(LOCOID_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "LOCOID_PYTHON=ON needs pybind11 and Python development headers "
                      "(Debian: pybind11-dev python3-dev; scripts/bootstrap.sh installs them)")
endif()
if(LOCOID_PYTHON)
  message(STATUS "locoid Python package: on (${Python_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
else()
  message(STATUS "locoid Python package: off (pybind11 found: ${pybind11_FOUND}, "
                 "sanitizers: ${LOCOID_SANITIZE}); its tests are reported as skipped")
endif()

