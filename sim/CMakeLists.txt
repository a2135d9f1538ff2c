# The simulated world: SUMO traffic (libsumo in-process), Embree LiDAR, detector emulator.
find_package(SUMO CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

add_library(slammot_sim)
target_include_directories(slammot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slammot_sim PUBLIC slammot PRIVATE SUMO::libsumocpp embree yaml-cpp TBB::tbb
                      Threads::Threads)
target_compile_definitions(slammot_sim PRIVATE SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
slammot_set_warnings(slammot_sim)

# Source lists per area (src/<area>/*.cmake, each `target_sources(slammot_sim PRIVATE ...)`).
file(GLOB SLAMMOT_SIM_AREA_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cmake)
foreach(f ${SLAMMOT_SIM_AREA_LISTS})
  include(${f})
endforeach()
# A library needs at least one source.
target_sources(slammot_sim PRIVATE src/sim_info.cpp)
