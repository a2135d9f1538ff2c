add_library(slammot_odometry_testsupport STATIC synthetic_scene.cpp)
target_link_libraries(slammot_odometry_testsupport PUBLIC slammot)
target_include_directories(slammot_odometry_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
slammot_set_warnings(slammot_odometry_testsupport)

slammot_add_test(NAME test_odometry
  SOURCES
    voxel_structures_test.cpp
    scan_filter_test.cpp
    deskew_test.cpp
    icp_test.cpp
    keyframe_test.cpp
    lidar_odometry_test.cpp
    calibrated_covariance_test.cpp
  LIBS slammot slammot_odometry_testsupport)

# Real KITTI scans and a longer synthetic drive (integration).
slammot_add_test(NAME test_odometry_integration
  SOURCES
    kitti_odometry_test.cpp
    synthetic_drive_test.cpp
  LIBS slammot slammot_eval slammot_odometry_testsupport
  LABELS integration)

# Raw simulated sweeps of the smoke scenario (libsumo + Embree; integration).
slammot_add_test(NAME test_odometry_sim
  SOURCES sim_drive_test.cpp
  LIBS slammot slammot_sim slammot_driver
  LABELS integration)
