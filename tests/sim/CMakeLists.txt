find_package(SUMO CONFIG REQUIRED)

slammot_add_test(NAME test_sim_unit
  SOURCES lidar_scanner_test.cpp lidar_shading_test.cpp visibility_test.cpp scenario_test.cpp
  LIBS slammot_sim
  LABELS unit)
# lidar_shading_test.cpp switches the ray caster's AVX2 shading (sim/src/lidar/shade_avx2.hpp).
target_include_directories(test_sim_unit PRIVATE ${PROJECT_SOURCE_DIR}/sim/src/lidar)

# Runs SUMO (libsumo, one simulation per process at a time); reads SUMO directly to cross-check.
slammot_add_test(NAME test_sim_run
  SOURCES simulation_test.cpp
  LIBS slammot_sim SUMO::libsumocpp
  LABELS integration)

# `slammot export` round trip through the project's KITTI readers (runs SUMO).
slammot_add_test(NAME test_sim_export
  SOURCES export_test.cpp
  LIBS slammot_driver
  LABELS integration)

# Issue 17's round trip: export -> `slammot kitti --root` full mode vs `slammot run` (runs SUMO
# three times, about a minute).
slammot_add_test(NAME test_sim_export_full_replay
  SOURCES export_full_replay_test.cpp
  LIBS slammot_driver yaml-cpp
  LABELS integration)
