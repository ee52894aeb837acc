# The `locoid` command. Everything but main.cpp is a library so tests/cli can link the pieces.
add_library(locoid_cli STATIC
  option_values.cpp
  synth_command.cpp
  identify_command.cpp
  score_json.cpp
  score_command.cpp
  suite_case_builders.cpp
  suite_cases.cpp
  suite_cases_noise.cpp
  suite_cases_output_only.cpp
  suite_cases_daisy.cpp
  suite_cases_locomotion.cpp
  suite_runner.cpp
  builtin_implementations.cpp
  subprocess.cpp
  external_implementation.cpp
  baseline.cpp
  report_renderer.cpp
  results_json.cpp
  summary_table.cpp
  suite_command.cpp
  bvh_command.cpp
  learn_command.cpp
  walk_command.cpp
  eval_command.cpp
)
target_include_directories(locoid_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_cli PUBLIC cxx_std_20)
# The report renderer (reports/render_report.py) and the default data folder (../shared/data)
# are found beside the source tree the binary was built from.
target_compile_definitions(locoid_cli PRIVATE LOCOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# CLI11 is header-only in Debian (/usr/include/CLI), without a CMake config in some versions.
if(TARGET CLI11::CLI11)
  target_link_libraries(locoid_cli PUBLIC CLI11::CLI11)
endif()
target_link_libraries(locoid_cli
  PUBLIC locoid::ident locoid::synthetic locoid::metrics locoid::io locoid::skeleton locoid::slicot
         locoid::rotation nlohmann_json::nlohmann_json
  PRIVATE locoid_warnings)

add_executable(locoid main.cpp)
target_link_libraries(locoid PRIVATE locoid_cli locoid_warnings)
