# The report a person opens (index.html, src/run/report_html.hpp): a short run, a run
# without figures or analysis, a small ensemble and a small sweep, each page opened in headless Chromium;
# skipped (exit 77) without chromium. The screenshots stay in the build tree.
add_test(NAME report_browser_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
                 --granpipe ${PROJECT_BINARY_DIR}/granpipe
                 --out ${CMAKE_CURRENT_BINARY_DIR}/report_browser_test)
set_tests_properties(report_browser_test PROPERTIES LABELS integration SKIP_RETURN_CODE 77
                     TIMEOUT 3000)
