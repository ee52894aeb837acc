# `cmake --install BUILD --prefix P` (docs/install.md): the `locoid` command, the static libraries
# with their public headers, and the CMake package `find_package(locoid CONFIG)` whose targets are
# locoid::<name>, with the libraries' own dependencies found by find_dependency
# (cmake/locoidConfig.cmake.in). Components: `runtime` (the command), `dev` (libraries, headers,
# package), `python` (python/CMakeLists.txt).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(LOCOID_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/locoid)

# locoid_install_library(<name>): installs the library locoid_<name> into the package as
# locoid::<name>, and the headers (*.hpp, detail/ included: public headers include them) of its
# source folder under include/locoid/<folder>, the path they have in the repository. One call per
# library of the package (the list in the top-level CMakeLists.txt).
function(locoid_install_library name)
  get_target_property(folder locoid_${name} SOURCE_DIR)
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${folder})
  set_target_properties(locoid_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS locoid_${name} EXPORT locoidTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  get_target_property(type locoid_${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    # A group (locoid::reference): its members install their folders; the group's own folder
    # holds only the headers they share (reference/enum_names.hpp).
    file(GLOB headers ${folder}/*.hpp)
    install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/locoid/${relative}
            COMPONENT dev)
  else()
    install(DIRECTORY ${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/locoid/${relative}
            COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
  endif()
endfunction()

# locoid_install_package(): the export set as locoidTargets.cmake, the config file that finds the
# dependencies first, and the version file (same major version: SameMajorVersion).
function(locoid_install_package)
  install(EXPORT locoidTargets NAMESPACE locoid:: DESTINATION ${LOCOID_INSTALL_CMAKEDIR}
          COMPONENT dev)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/locoidConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/locoidConfig.cmake
                                INSTALL_DESTINATION ${LOCOID_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/locoidConfigVersion.cmake
                                   COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/locoidConfig.cmake
                ${PROJECT_BINARY_DIR}/locoidConfigVersion.cmake
          DESTINATION ${LOCOID_INSTALL_CMAKEDIR} COMPONENT dev)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/THIRD_PARTY.md
          DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
endfunction()
