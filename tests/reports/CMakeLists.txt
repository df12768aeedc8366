# Reports people open, checked without a browser and in a real one (the
# system chromium, headless, driven by playwright-core pinned in node/ and
# installed by scripts/setup-node.sh): the browser checks are skipped (77)
# only where chromium or the driver package is missing.
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})

# `liondance compare --report`: make_report.sh checks the page is
# self-contained, its data inlined, deterministic and swapped in whole;
# check_report.js checks it in chromium.
add_test(NAME reports.compare_report_self_contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_report.sh $<TARGET_FILE:liondance> ${out}/compare)
set_tests_properties(reports.compare_report_self_contained PROPERTIES FIXTURES_SETUP compare_report TIMEOUT 60)
add_test(NAME reports.compare_report_in_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh ${out}/compare/report/index.html
                 ${out}/compare_report.png --rows 5 --counts pass=2,fail=1,unreadable=1,missing=1,warn=0,mismatch=0)
set_tests_properties(reports.compare_report_in_browser PROPERTIES FIXTURES_REQUIRED compare_report
                                                                  SKIP_RETURN_CODE 77 TIMEOUT 120)

# scripts/sweep's report.html; the screenshot is kept as out/sweep_report.png.
add_test(NAME reports.sweep_report_in_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_report_test.sh $<TARGET_FILE:liondance> ${LIONDANCE_SCENES_DIR}
                 ${out}/sweep ${out}/sweep_report.png)
set_tests_properties(reports.sweep_report_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)
