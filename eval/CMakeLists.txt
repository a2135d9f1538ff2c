# eval/: metrics, KITTI readers/writers and trajectory file formats (`slammot_eval`). Core types
# only: no sim/, no driver/, no yaml-cpp, no SUMO or Embree (tests/purity checks the includes;
# docs/ARCHITECTURE.md). The commands built on it live in driver/, the CLI in cli/.
find_package(nlohmann_json 3 REQUIRED)

add_library(slammot_eval)
target_include_directories(slammot_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slammot_eval PUBLIC slammot nlohmann_json::nlohmann_json)
slammot_set_warnings(slammot_eval)
target_sources(slammot_eval PRIVATE src/run_paths.cpp)

# Source lists per area (src/<area>/*.cmake: metrics, kitti, trajectory), each adding to
# slammot_eval.
file(GLOB SLAMMOT_EVAL_AREA_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cmake)
foreach(f ${SLAMMOT_EVAL_AREA_LISTS})
  include(${f})
endforeach()
