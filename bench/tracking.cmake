# Tracking benchmarks (issue 6): ms per frame with 30 live tracks, per method.
add_executable(bench_tracking ${CMAKE_CURRENT_LIST_DIR}/tracking_bench.cpp)
target_link_libraries(bench_tracking PRIVATE slammot benchmark::benchmark benchmark::benchmark_main)
slammot_set_warnings(bench_tracking)
