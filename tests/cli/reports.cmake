# Report parts and pages (issue 26, and issue 24's merge of two runs): every field of a part
# checked before the merge uses it, only one run's parts merge, and a page with hostile names
# and forged texts runs no script in a real browser.
add_test(NAME "cli: report parts are checked and only one run's merge"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/report_parts.sh $<TARGET_FILE:glint>
                 ${CMAKE_BINARY_DIR}/test-scratch/report-parts)
add_test(NAME "cli: report pages run no script (headless Chromium)"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/report_page_browser.sh $<TARGET_FILE:glint>
                 ${CMAKE_BINARY_DIR}/test-scratch/report-browser)
set_tests_properties("cli: report pages run no script (headless Chromium)" PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600)
