# The reports (scripts/demcal_plots and the `report` program): the python unit tests and the
# page in headless Chromium. Both skip (exit 77) when their packages are missing.
add_test(NAME demcal_plots_unit
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_demcal_plots.py
                 ${CMAKE_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/demcal_plots_unit)
set_tests_properties(demcal_plots_unit PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)

add_test(NAME report_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE_DIR:report>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
set_tests_properties(report_browser PROPERTIES LABELS unit TIMEOUT 600 SKIP_RETURN_CODE 77)
