# Pipeline area of the core: SlamMot, which runs odometry then tracking (separate, ab3dmot) or the
# joint backend per frame, like kiss-icp's pipeline/ over its core/.
target_sources(slammot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/slam_mot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/slam_mot_config.cpp
)
