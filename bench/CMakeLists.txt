# Google Benchmark targets; one bench/<area>.cmake per area, each owned by that area.
find_package(benchmark REQUIRED)

add_executable(bench_core core_bench.cpp)
target_link_libraries(bench_core PRIVATE slammot benchmark::benchmark benchmark::benchmark_main)
slammot_set_warnings(bench_core)

file(GLOB SLAMMOT_BENCH_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${SLAMMOT_BENCH_AREAS})
  include(${f})
endforeach()
