target_sources(slammot_sim PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/lidar_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lidar_yaml.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lidar_scanner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lidar_cast.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shade_avx2.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_cull.cpp
  ${CMAKE_CURRENT_LIST_DIR}/visibility.cpp)
