find_package(SUMO CONFIG REQUIRED)

# Every committed scenario loads, its ego departs, a few frames carry points and GT (seconds).
slammot_add_test(NAME test_scenarios
  SOURCES scenarios_test.cpp
  LIBS slammot_sim
  LABELS unit)

# Every committed scenario for its whole duration (minutes); reads SUMO's vehicle count directly.
slammot_add_test(NAME test_scenarios_full
  SOURCES scenarios_full_test.cpp
  LIBS slammot_sim SUMO::libsumocpp
  LABELS integration)

# Pedestrians and cyclists of the VRU scenarios in the ground truth, with points on them (seconds).
slammot_add_test(NAME test_vru_scenarios
  SOURCES vru_scenarios_test.cpp
  LIBS slammot_sim
  LABELS unit)
