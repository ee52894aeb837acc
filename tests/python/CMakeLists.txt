# tests/python: the Python package (python/) with pytest, one ctest entry per test file, run by
# the interpreter the package was built for, with build/python on PYTHONPATH. Without the package
# (no pybind11, or LOCOID_PYTHON=OFF) each entry is reported as skipped, saying why.
file(GLOB _python_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} test_*.py)
foreach(_file ${_python_tests})
  get_filename_component(_name ${_file} NAME_WE)
  if(TARGET locoid_python)
    add_test(NAME python.${_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/${_file})
    set_tests_properties(python.${_name} PROPERTIES
      TIMEOUT 300 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LOCOID_EXE=$<TARGET_FILE:locoid>;LOCOID_DATA_DIR=${LOCOID_DATA_DIR};OPENBLAS_NUM_THREADS=1")
  else()
    add_test(NAME python.${_name}
             COMMAND ${CMAKE_COMMAND} -E echo
                     "skipped: the locoid Python package is not built (LOCOID_PYTHON=OFF or no pybind11: install pybind11-dev python3-dev, scripts/bootstrap.sh)")
    set_tests_properties(python.${_name} PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped: ")
  endif()
endforeach()
