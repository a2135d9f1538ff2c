# KITTI I/O of slammot_eval: readers/writers for scans, calibration, poses, oxts, detections and
# tracking results (the label/result-file reader and the seqmap live in tracking_file.*).
target_sources(slammot_eval PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/text_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plausibility.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_warnings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/velodyne.cpp
  ${CMAKE_CURRENT_LIST_DIR}/point_times.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calib.cpp
  ${CMAKE_CURRENT_LIST_DIR}/poses.cpp
  ${CMAKE_CURRENT_LIST_DIR}/oxts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/oxts_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/score_calibration.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_projection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detections_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/result_writer.cpp)
