slammot_add_test(NAME test_kitti
  SOURCES
    velodyne_test.cpp
    calib_test.cpp
    poses_test.cpp
    oxts_test.cpp
    score_calibration_test.cpp
    image_projection_test.cpp
    detections_file_test.cpp
    result_writer_test.cpp
    plausibility_test.cpp
  LIBS slammot_eval)

# The replay lives in slammot_driver.
slammot_add_test(NAME test_kitti_replay
  SOURCES replay_test.cpp replay_trajectories_test.cpp
  LIBS slammot_driver)

slammot_add_test(NAME test_kitti_replay_full
  SOURCES replay_full_mode_test.cpp
  LIBS slammot_driver
  LABELS integration)

# The val replay's figures (BENCHMARKS.md): about 30 s.
slammot_add_test(NAME test_kitti_val_figures
  SOURCES kitti_val_figures_test.cpp
  LIBS slammot_driver
  LABELS integration)
