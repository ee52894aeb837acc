# The `locoid` Python package (docs/python.md): the extension locoid._locoid and the pure-Python
# modules of python/locoid/, both into build/python/locoid/, so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import locoid"` works from the build tree.
# LOCOID_PYTHON, the interpreter and pybind11 are found by cmake/LocoidPython.cmake.
if(NOT LOCOID_PYTHON)
  return()
endif()

pybind11_add_module(locoid_python MODULE NO_EXTRAS  # no LTO (a slow link on 2 cores), no strip
  module.cpp
  errors.cpp
  arrays.cpp
  json_values.cpp
  model_bindings.cpp
  data_bindings.cpp
  suite_bindings.cpp
  motion_bindings.cpp
)
# The pybind11 headers are SYSTEM includes (pybind11_add_module marks them so): -Wall -Wextra
# -Wpedantic apply to our sources only.
target_link_libraries(locoid_python PRIVATE locoid::app locoid_warnings)  # no cli/, no CLI11

# The module links the project's static libraries into a shared object, so they are compiled
# -fPIC (PIE objects cannot be: thread-local variables, preemptible symbols), and, because GCC's
# -fPIC lets any global function be interposed, which blocks inlining and IPA across them, with
# -fno-semantic-interposition: the code stays what the PIE build makes. Only those libraries
# (the module's link closure): the executables and their objects are built as without Python.
function(locoid_python_pic target)
  get_target_property(type ${target} TYPE)
  get_target_property(imported ${target} IMPORTED)
  if(imported OR NOT type MATCHES "STATIC_LIBRARY|MODULE_LIBRARY")
    return()
  endif()
  get_property(done GLOBAL PROPERTY _locoid_python_pic_${target})
  if(done)
    return()
  endif()
  set_property(GLOBAL PROPERTY _locoid_python_pic_${target} TRUE)
  set_property(TARGET ${target} PROPERTY POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  get_target_property(deps ${target} LINK_LIBRARIES)
  foreach(dep ${deps})
    if(TARGET ${dep})
      get_target_property(aliased ${dep} ALIASED_TARGET)
      if(aliased)
        set(dep ${aliased})
      endif()
      locoid_python_pic(${dep})
    endif()
  endforeach()
endfunction()
locoid_python_pic(locoid_python)
target_include_directories(locoid_python PRIVATE ${PROJECT_SOURCE_DIR})
# The static libraries are -fPIC (cmake/LocoidPython.cmake); the version script exports only
# PyInit__locoid, so that the libraries' symbols (Eigen, nlohmann, our own) never clash with or
# are preempted by another extension's.
target_link_options(locoid_python PRIVATE
                    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_target_properties(locoid_python PROPERTIES
  OUTPUT_NAME _locoid
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/locoid
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

# The pure-Python modules and the stubs, copied beside the extension (re-copied when they change).
file(GLOB _locoid_py_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/locoid
     ${CMAKE_CURRENT_SOURCE_DIR}/locoid/*.py ${CMAKE_CURRENT_SOURCE_DIR}/locoid/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/locoid/py.typed)
foreach(_file ${_locoid_py_files})
  configure_file(locoid/${_file} ${PROJECT_BINARY_DIR}/python/locoid/${_file} COPYONLY)
endforeach()

# Install (component python): the package folder locoid/ (the extension, the modules, the stubs)
# into LOCOID_PYTHON_INSTALL_DIR: by default Debian's dist-packages under the prefix (the .deb:
# /usr/lib/python3/dist-packages), "." for `pip install .` (setup.py, scikit-build), whose
# install tree is the package root. `cmake --build B --target install-python` installs only it.
set(LOCOID_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the locoid package folder is installed, relative to the prefix")
install(TARGETS locoid_python LIBRARY DESTINATION ${LOCOID_PYTHON_INSTALL_DIR}/locoid
        COMPONENT python)
install(DIRECTORY ${PROJECT_BINARY_DIR}/python/locoid/ DESTINATION ${LOCOID_PYTHON_INSTALL_DIR}/locoid
        COMPONENT python FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed"
        PATTERN "__pycache__" EXCLUDE)
add_custom_target(install-python
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --component python
  DEPENDS locoid_python
  COMMENT "Installing the locoid Python package")
