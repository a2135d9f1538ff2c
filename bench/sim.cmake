# Simulator cost per frame (docs/targets.md): ray cast of one HDL-64E scan, scene update,
# visibility, and whole SimulatedRun frames of the default scenario (SUMO + scene + rays + ground
# truth).
add_executable(bench_sim ${CMAKE_CURRENT_LIST_DIR}/sim_bench.cpp
                         ${CMAKE_CURRENT_LIST_DIR}/raycast_floor_bench.cpp)
# The floor benchmark casts into the Embree scene behind Scene (sim/src/lidar/scene_impl.hpp).
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/sim/src/lidar)
target_link_libraries(bench_sim PRIVATE slammot_sim benchmark::benchmark benchmark::benchmark_main)
slammot_set_warnings(bench_sim)
