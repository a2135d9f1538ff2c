target_sources(slammot_sim PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/sumo_xml.cpp
  ${CMAKE_CURRENT_LIST_DIR}/block_buildings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/street_furniture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scenario_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scenario_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/text_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/yaml_keys.cpp)
