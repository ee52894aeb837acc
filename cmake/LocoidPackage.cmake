# `cpack -G DEB` in a build tree (docs/install.md): one .deb with the command, the libraries, the
# headers, the CMake package and the Python module, installed under /usr. Its Depends are what
# dpkg-shlibdeps finds the binaries need (OpenBLAS, LAPACKE, CSDP, SLICOT, HDF5, ...) plus the
# interpreter the module was built for and NumPy; the -dev packages a consumer of the CMake package
# compiles against, and what the report renderer uses, are Recommends (the command and the module
# run without them).
set(CPACK_PACKAGE_NAME locoid)
set(CPACK_PACKAGE_VENDOR "the locoid authors")
set(CPACK_PACKAGE_CONTACT "the locoid authors <locoid@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "subspace identification (MOESP) and locomotion models: command, C++ and Python libraries")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # locoid_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # needs dpkg-dev (scripts/bootstrap.sh)
set(_locoid_deb_depends "")
if(LOCOID_PYTHON)
  # The module is built for one interpreter (its ABI tag, e.g. cpython-311): that minor version.
  math(EXPR _locoid_python_next_minor "${Python_VERSION_MINOR} + 1")
  set(_locoid_deb_depends "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), "
                          "python3 (<< ${Python_VERSION_MAJOR}.${_locoid_python_next_minor}), "
                          "python3-numpy")
  string(JOIN "" _locoid_deb_depends ${_locoid_deb_depends})
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${_locoid_deb_depends}")
# python3-matplotlib and libjs-three: the HTML report of `locoid suite` (reports/).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "python3-matplotlib, libjs-three, cmake, g++, pkg-config, libeigen3-dev, libopenblas-dev, liblapacke-dev, libhdf5-dev, nlohmann-json3-dev, libsdp-dev, libslicot-dev")
include(CPack)
