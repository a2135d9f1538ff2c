# PCD map output (PCL io). PCL's headers are included as system headers: they do not build
# warning-free under the project's -Wpedantic -Wshadow.
# Debian's VTK (pulled in by PCL io) names MPI::MPI_C in its link interface without finding it.
enable_language(C)
find_package(MPI QUIET COMPONENTS C)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/static_map_pcd.cpp)
target_include_directories(slammot_driver SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(slammot_driver PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES})
