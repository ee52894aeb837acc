# tests/reports: the report renderer (reports/render_report.py, Python with Debian's matplotlib)
# and its page in headless Chromium (Debian's chromium). Outputs stay in this build directory:
# report-fixture/, report-quick/ and report-synthesis/ hold index.html, the plots and
# screenshot.png.
set(LOCOID_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, h5py and matplotlib")

add_test(NAME reports.loader
         COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_results_loader.py -v)
add_test(NAME reports.plot_sections
         COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_sections.py -v)
add_test(NAME reports.page_checker
         COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_page.py -v Checker)
add_test(NAME reports.fixture_page
         COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_page.py -v
                 RenderedPages.test_fixture_report RenderedPages.test_results_without_optional_sections)
add_test(NAME reports.synthesis_plots
         COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_synthesis.py -v
                 SynthesisPlots PlayerChecker)
set_tests_properties(reports.loader reports.plot_sections reports.page_checker reports.fixture_page
                     reports.synthesis_plots
                     PROPERTIES
                     TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

if(TARGET locoid)
  add_test(NAME reports.quick_suite_page
           COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_page.py -v
                   RenderedPages.test_quick_suite_report)
  set_tests_properties(reports.quick_suite_page PROPERTIES
                       TIMEOUT 300 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       ENVIRONMENT "LOCOID_EXE=$<TARGET_FILE:locoid>;OPENBLAS_NUM_THREADS=1")
  # The 3D player on BVHs made by `locoid synth walk`, WebGL through SwiftShader; the page stays
  # in report-synthesis/ (screenshot-canvas.png: the player's canvas as read back).
  add_test(NAME reports.synthesis_player_page
           COMMAND ${LOCOID_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_synthesis.py -v SynthesisPage)
  set_tests_properties(reports.synthesis_player_page PROPERTIES
                       TIMEOUT 300 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       ENVIRONMENT "LOCOID_EXE=$<TARGET_FILE:locoid>")
endif()
