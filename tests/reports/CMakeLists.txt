# tests/reports: the report renderer (the package reports/, Python with Debian's matplotlib) and
# its page in headless Chromium (Debian's chromium), run as `python3 -m unittest tests.reports.X`
# with the repository top on PYTHONPATH, so `reports` and `tests.reports` import as packages.
# Outputs stay in this build directory: report-fixture/, report-quick/ and report-synthesis/ hold
# index.html, the plots and screenshot.png.
set(LOCOID_REPORTS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, h5py and matplotlib")

# Every report test is labelled python; those that run no locoid executable also python-only, which
# the sanitizer build skips (`ctest -LE python-only`): they would run the same Python code twice.
function(locoid_report_test name module)
  add_test(NAME reports.${name} COMMAND ${LOCOID_REPORTS_PYTHON} -m unittest -v ${module} ${ARGN})
  set_tests_properties(reports.${name} PROPERTIES
                       TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}" LABELS "python;python-only")
endfunction()

locoid_report_test(loader tests.reports.test_results_loader)
locoid_report_test(plot_sections tests.reports.test_plot_sections)
locoid_report_test(page_checker tests.reports.test_report_page.Checker)
locoid_report_test(fixture_page tests.reports.test_report_page.RenderedPages.test_fixture_report
                   tests.reports.test_report_page.RenderedPages.test_results_without_optional_sections)
locoid_report_test(synthesis_plots tests.reports.test_synthesis.SynthesisPlots
                   tests.reports.test_synthesis.PlayerChecker)
locoid_report_test(view_renderer tests.reports.test_view.RenderViewErrors)

if(TARGET locoid)
  locoid_report_test(quick_suite_page tests.reports.test_report_page.RenderedPages.test_quick_suite_report)
  set_tests_properties(reports.quick_suite_page PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT
                       "PYTHONPATH=${PROJECT_SOURCE_DIR};LOCOID_EXE=$<TARGET_FILE:locoid>;OPENBLAS_NUM_THREADS=1")
  # The 3D player on BVHs made by `locoid synth walk`, WebGL through SwiftShader; the page stays
  # in report-synthesis/ (screenshot-canvas.png: the player's canvas as read back).
  locoid_report_test(synthesis_player_page tests.reports.test_synthesis.SynthesisPage)
  set_tests_properties(reports.synthesis_player_page PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT
                       "PYTHONPATH=${PROJECT_SOURCE_DIR};LOCOID_EXE=$<TARGET_FILE:locoid>")
  # `locoid view`'s page in headless Chromium, as the report's player; it stays in view-page/.
  locoid_report_test(view_page tests.reports.test_view.ViewPage)
  set_tests_properties(reports.view_page PROPERTIES TIMEOUT 300 LABELS python ENVIRONMENT
                       "PYTHONPATH=${PROJECT_SOURCE_DIR};LOCOID_EXE=$<TARGET_FILE:locoid>")
endif()
