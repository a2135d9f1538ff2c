slammot_add_test(NAME test_joint
  SOURCES
    marginalization_test.cpp
    ego_covariance_test.cpp
    ego_covariance_model_test.cpp
    ego_decoupling_test.cpp
    ego_trust_test.cpp
    solve_guard_test.cpp
    ego_keyframe_window_test.cpp
    joint_backend_test.cpp
    slam_mot_test.cpp
  LIBS slammot slammot_odometry_testsupport)
