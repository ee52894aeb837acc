# locoid_suite: the validation suite (docs/suite.md) that `locoid suite` runs. case.hpp is the
# vocabulary, runner.* judges the cases, run.* is one whole run (options in, verdict out);
# cases/ holds the battery (one file per group), implementations/ what can be run, results/
# what is written (results.json, baselines, the summary table).
add_library(locoid_suite STATIC
  runner.cpp
  run.cpp
  data_folder.cpp
  report_renderer.cpp
  implementations/builtin.cpp
  implementations/external.cpp
  implementations/foreign_model.cpp
  implementations/in_process.cpp
  implementations/subprocess.cpp
  cases/battery.cpp
  cases/builders.cpp
  cases/exactness.cpp
  cases/consistency.cpp
  cases/noise.cpp
  cases/multi_dataset.cpp
  cases/feedthrough.cpp
  cases/bd_method.cpp
  cases/x0_method.cpp
  cases/order_selection.cpp
  cases/stability.cpp
  cases/output_only.cpp
  cases/daisy.cpp
  cases/locomotion.cpp
  cases/synthesis.cpp
  cases/walk_records.cpp
  cases/generality.cpp
  results/baseline.cpp
  results/verdict_counts.cpp
  results/results_json.cpp
  results/score_json.cpp
  results/motion_json.cpp
  results/summary_table.cpp
)
add_library(locoid::suite ALIAS locoid_suite)
locoid_library_usage(locoid_suite)
# The report renderer (reports/render_report.py) and the team's data folder (../shared/data,
# data_folder.hpp) are found beside the source tree the binary was built from.
target_compile_definitions(locoid_suite PRIVATE LOCOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(locoid_suite
  PUBLIC locoid::ident locoid::synthetic locoid::metrics locoid::io locoid::skeleton locoid::slicot
         locoid::rotation locoid::locomotion nlohmann_json::nlohmann_json
)
