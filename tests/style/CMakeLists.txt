# The house limits on size (sources <= 300 lines; functions <= 60 lines in slammot/, driver/ and
# cli/), and a self-test showing the checker can fail.
add_test(NAME code_size COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-code-size
         ${PROJECT_SOURCE_DIR})
add_test(NAME code_size_self_test COMMAND /usr/bin/python3
         ${PROJECT_SOURCE_DIR}/scripts/check-code-size --self-test)
set_tests_properties(code_size code_size_self_test PROPERTIES LABELS unit)
