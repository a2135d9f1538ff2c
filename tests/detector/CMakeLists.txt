slammot_add_test(NAME test_detector
  SOURCES
    detector_model_test.cpp
    detector_config_test.cpp
    class_profiles_test.cpp
    detector_emulator_test.cpp
    detector_false_positive_test.cpp
    detector_noise_test.cpp
    detector_stats_test.cpp
    persistent_fp_test.cpp
  LIBS slammot_sim yaml-cpp)

# Runs scripts/kitti-detector-stats and kitti-detector-error-stats on ../shared/kitti (skips
# without it).
slammot_add_test(NAME test_detector_kitti_stats
  SOURCES kitti_detector_stats_test.cpp kitti_error_stats_test.cpp
  LIBS slammot_sim yaml-cpp)
