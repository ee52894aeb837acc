# A fuzzing tree (-DLOCOID_FUZZ=ON with clang; fuzz/run_bvh_fuzzer.sh) is its own build: there every
# library is compiled with libFuzzer's coverage instrumentation and ASan/UBSan, so the fuzzers
# link the libraries themselves instead of recompiling their sources.
set(LOCOID_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)

# locoid_add_library(<name> SOURCES <file>... [PUBLIC <dep>...] [PRIVATE <dep>...])
# One static library per folder (DESIGN.md section 3): locoid_<name> with the alias locoid::<name>,
# the repository root as include directory (#include "reference/ident/identify.hpp"), C++20 and
# the warning flags. Every source and link dependency is given in this one call, so a folder's
# CMakeLists.txt is the complete list of what the library is and needs.
function(locoid_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_SOURCES)
    message(FATAL_ERROR "locoid_add_library(${name}): expected SOURCES ... [PUBLIC ...] "
                        "[PRIVATE ...], got '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  add_library(locoid_${name} STATIC ${ARG_SOURCES})
  add_library(locoid::${name} ALIAS locoid_${name})
  target_include_directories(locoid_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_features(locoid_${name} PUBLIC cxx_std_20)
  target_link_libraries(locoid_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} locoid_warnings)
  if(LOCOID_FUZZ)
    target_compile_options(locoid_${name} PRIVATE ${LOCOID_FUZZ_FLAGS})
    target_link_options(locoid_${name} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

