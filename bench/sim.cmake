# Simulator cost per frame (docs/targets.md): ray cast of one HDL-64E scan, scene update,
# visibility, and whole SimulatedRun frames of the default scenario (SUMO + scene + rays + ground
# truth).
add_executable(bench_sim ${CMAKE_CURRENT_LIST_DIR}/sim_bench.cpp)
target_link_libraries(bench_sim PRIVATE slammot_sim benchmark::benchmark benchmark::benchmark_main)
slammot_set_warnings(bench_sim)
