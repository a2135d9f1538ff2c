target_sources(slammot_sim PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/person_extent.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sumo_traffic.cpp
  ${CMAKE_CURRENT_LIST_DIR}/simulation.cpp)
