target_sources(slammot PRIVATE
  src/odometry/adaptive_threshold.cpp
  src/odometry/deskew.cpp
  src/odometry/keyframe_tracker.cpp
  src/odometry/lidar_odometry.cpp
  src/odometry/odometry_config.cpp
  src/odometry/scan_to_map_icp.cpp
  src/odometry/scan_filter.cpp
  src/odometry/static_map.cpp
  src/odometry/voxel_downsample.cpp
  src/odometry/voxel_hash_map.cpp
  src/odometry/voxel_index_table.cpp
)
