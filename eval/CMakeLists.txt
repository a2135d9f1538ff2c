# eval/: metrics and KITTI readers/writers (`slammot_eval`, core types only: no SUMO, no Embree),
# the run/export/sweep driver and reports (`slammot_driver`, uses sim/), and the `slammot` CLI.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB REQUIRED)

add_library(slammot_eval)
target_include_directories(slammot_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slammot_eval PUBLIC slammot nlohmann_json::nlohmann_json)
slammot_set_warnings(slammot_eval)
target_sources(slammot_eval PRIVATE src/version.cpp src/run_paths.cpp)

add_library(slammot_driver)
target_include_directories(slammot_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slammot_driver PUBLIC slammot slammot_eval slammot_sim PRIVATE yaml-cpp TBB::tbb)
target_compile_definitions(slammot_driver PRIVATE SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
slammot_set_warnings(slammot_driver)

# Source lists per area (src/<area>/*.cmake), each naming its target: `target_sources(slammot_eval
# PRIVATE ...)` for metrics/kitti (core types only), `slammot_driver` for export/run/report/replay/
# sweep (may use sim/).
file(GLOB SLAMMOT_EVAL_AREA_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cmake)
foreach(f ${SLAMMOT_EVAL_AREA_LISTS})
  include(${f})
endforeach()

# The CLI: app/main.cpp plus one app/cmd_<name>.cpp per subcommand, each registering itself.
file(GLOB SLAMMOT_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/cmd_*.cpp)
add_executable(slammot_cli app/main.cpp ${SLAMMOT_CLI_COMMANDS})
set_target_properties(slammot_cli PROPERTIES OUTPUT_NAME slammot
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(slammot_cli PRIVATE slammot_driver CLI11::CLI11 yaml-cpp)
target_compile_definitions(slammot_cli PRIVATE SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
slammot_set_warnings(slammot_cli)
