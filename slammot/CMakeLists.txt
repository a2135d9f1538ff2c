# The pure core: Eigen, Ceres and TBB only. Configures on its own (`cmake -S slammot`) as well as from the
# top level, which proves it needs nothing from sim/ or eval/.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(slammot_core CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/SlammotWarnings.cmake)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
# TBB parallelises the ICP correspondence search (compute only; the core stays free of I/O).
find_package(TBB REQUIRED)

add_library(slammot)
target_include_directories(slammot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slammot PUBLIC Eigen3::Eigen Ceres::ceres PRIVATE TBB::tbb)
target_compile_features(slammot PUBLIC cxx_std_17)
slammot_set_warnings(slammot)

# Source lists per area (src/<area>/*.cmake, each `target_sources(slammot PRIVATE ...)`), owned by
# that area so areas never edit a shared list.
file(GLOB SLAMMOT_AREA_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cmake)
foreach(f ${SLAMMOT_AREA_LISTS})
  include(${f})
endforeach()
