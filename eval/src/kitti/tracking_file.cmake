# KITTI tracking label/result files and seqmaps (owned by the evaluation area).
target_sources(slammot_eval PRIVATE ${CMAKE_CURRENT_LIST_DIR}/tracking_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/seqmap_check.cpp)
