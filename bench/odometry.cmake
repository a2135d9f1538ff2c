# LiDAR odometry: ms per HDL-64E-like scan (synthetic street, and the real KITTI scans if present).
add_executable(bench_odometry ${CMAKE_CURRENT_LIST_DIR}/odometry_bench.cpp
                              ${PROJECT_SOURCE_DIR}/tests/odometry/synthetic_scene.cpp)
target_include_directories(bench_odometry PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/odometry)
target_link_libraries(bench_odometry PRIVATE slammot slammot_eval benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bench_odometry PRIVATE
  SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SLAMMOT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
slammot_set_warnings(bench_odometry)
