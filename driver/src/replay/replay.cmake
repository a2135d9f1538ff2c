# The KITTI replay driver behind `slammot kitti` (uses the pipeline, KITTI I/O and the metrics).
target_sources(slammot_driver PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/kitti_sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_frame_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_replay.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_replay_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_command.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay_trajectories.cpp)
