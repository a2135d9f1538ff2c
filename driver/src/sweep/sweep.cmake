target_sources(slammot_driver PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/process_pool.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_command.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_jobs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sweep_merge.cpp)
