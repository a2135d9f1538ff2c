# Trajectory file formats of slammot_eval (core types only): TUM RGB-D for evo.
target_sources(slammot_eval PRIVATE ${CMAKE_CURRENT_LIST_DIR}/tum_file.cpp)
