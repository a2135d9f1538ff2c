# report.html of run, kitti and eval on small real outputs (smoke), checked with html.parser:
# sections, plots, well-formed alt attributes (tests/report/check_report.py).
set(REPORT_CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py)
set(REPORT_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
add_test(NAME report_checker_selftest COMMAND ${REPORT_CHECK} selftest)
set_tests_properties(report_checker_selftest PROPERTIES LABELS unit)
add_test(NAME report_run COMMAND ${REPORT_CHECK} run $<TARGET_FILE:slammot_cli> ${REPORT_OUT})
add_test(NAME report_kitti COMMAND ${REPORT_CHECK} kitti $<TARGET_FILE:slammot_cli> ${REPORT_OUT})
add_test(NAME report_eval COMMAND ${REPORT_CHECK} eval $<TARGET_FILE:slammot_cli> ${REPORT_OUT})
set_tests_properties(report_run report_kitti report_eval PROPERTIES LABELS integration TIMEOUT 600)
set_tests_properties(report_kitti PROPERTIES FIXTURES_SETUP report_kitti_out)
set_tests_properties(report_eval PROPERTIES FIXTURES_REQUIRED report_kitti_out)
