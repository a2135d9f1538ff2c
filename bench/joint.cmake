# Joint graph + pipeline (issue 7): ms per frame of the whole core with 30 tracks, and its
# flatness over a 3000-frame run (time per frame-index bucket, peak memory).
add_executable(bench_joint ${CMAKE_CURRENT_LIST_DIR}/joint_bench.cpp
                           ${PROJECT_SOURCE_DIR}/tests/odometry/synthetic_scene.cpp)
target_include_directories(bench_joint PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/odometry
                                               ${PROJECT_SOURCE_DIR}/tests/joint)
target_link_libraries(bench_joint PRIVATE slammot benchmark::benchmark benchmark::benchmark_main)
slammot_set_warnings(bench_joint)
