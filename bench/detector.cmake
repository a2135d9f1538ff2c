# Detector emulator throughput (one HDL-64E-sized frame with hit ids, 40 objects, clutter FPs).
add_executable(bench_detector ${CMAKE_CURRENT_LIST_DIR}/detector_bench.cpp)
target_link_libraries(bench_detector PRIVATE slammot_sim benchmark::benchmark benchmark::benchmark_main)
slammot_set_warnings(bench_detector)
