# The --out lifecycle shared by `slammot run` and `slammot kitti` (refuse, --force, marker).
target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/run_folder.cpp)
