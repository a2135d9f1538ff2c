# Scenario regression: each committed scenario, shortened to `expected.frames`, runs the whole
# pipeline for every method and must meet the figures in its scenario.yaml (a minute or two each;
# one CTest test, hence one process, per scenario). scripts/measure-expected refreshes the figures.
# The figures' parser and check live in slammot_driver (driver/check), shared with `slammot check`.
add_library(slammot_regression_figures INTERFACE)
target_link_libraries(slammot_regression_figures INTERFACE slammot_driver)

slammot_add_test(NAME test_regression
  SOURCES regression_test.cpp
  LIBS slammot_driver slammot_regression_figures
  LABELS integration)

# The `expected:` parser and the bound check (milliseconds).
slammot_add_test(NAME test_regression_figures
  SOURCES expected_figures_test.cpp
  LIBS slammot_regression_figures
  LABELS unit)
