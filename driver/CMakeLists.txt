# driver/: the commands behind the CLI (`slammot_driver`): run, replay, sweep, report, export, map,
# check, fidelity, bench and eval (score). Uses slammot_eval, slammot_sim and the core; the CLI in
# cli/ only parses options and calls one function here (docs/ARCHITECTURE.md).
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TBB REQUIRED)

add_library(slammot_driver)
target_include_directories(slammot_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slammot_driver PUBLIC slammot slammot_eval slammot_sim PRIVATE yaml-cpp TBB::tbb)
target_compile_definitions(slammot_driver PRIVATE SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
slammot_set_warnings(slammot_driver)
target_sources(slammot_driver PRIVATE src/version.cpp src/command_errors.cpp)

# Source lists per area (src/<area>/*.cmake), each adding to slammot_driver.
file(GLOB SLAMMOT_DRIVER_AREA_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cmake)
foreach(f ${SLAMMOT_DRIVER_AREA_LISTS})
  include(${f})
endforeach()
