# A fuzzing tree (-DLOCOID_FUZZ=ON with clang; fuzz/run_bvh_fuzzer.sh) is its own build: there every
# library is compiled with libFuzzer's coverage instrumentation and ASan/UBSan, so the fuzzers
# link the libraries themselves instead of recompiling their sources.
set(LOCOID_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)

# locoid_library_usage(<target>): what every library of the project has, in the build tree and
# once installed (cmake/LocoidInstall.cmake): as include directory the repository root in the
# build and include/locoid once installed (so the headers keep their paths:
# "reference/ident/identify.hpp"), C++20, and the warning flags for the build only (they are not
# a consumer's business).
function(locoid_library_usage target)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:include/locoid>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:locoid_warnings>)
endfunction()

# locoid_add_library(<name> SOURCES <file>... [PUBLIC <dep>...] [PRIVATE <dep>...])
# One static library per folder (DESIGN.md section 3): locoid_<name> with the alias locoid::<name>,
# and what locoid_library_usage gives. Every source and link dependency is given in this one
# call, so a folder's CMakeLists.txt is the complete list of what the library is and needs.
function(locoid_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_SOURCES)
    message(FATAL_ERROR "locoid_add_library(${name}): expected SOURCES ... [PUBLIC ...] "
                        "[PRIVATE ...], got '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  add_library(locoid_${name} STATIC ${ARG_SOURCES})
  add_library(locoid::${name} ALIAS locoid_${name})
  locoid_library_usage(locoid_${name})
  target_link_libraries(locoid_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  if(LOCOID_FUZZ)
    target_compile_options(locoid_${name} PRIVATE ${LOCOID_FUZZ_FLAGS})
    target_link_options(locoid_${name} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

