target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/report.cpp)
