# `slammot check`: the scenarios' `expected:` blocks as verdicts (also read by tests/regression),
# JUnit XML for CI systems.
target_sources(slammot_driver PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/check_command.cpp
  ${CMAKE_CURRENT_LIST_DIR}/expected_figures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/junit_xml.cpp)
