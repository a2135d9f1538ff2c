# Fuzzing of the KITTI parsers. The replay test (a short, seeded mutation run over corpus/) always
# builds and runs; the libFuzzer target needs clang: see README.md.
slammot_add_test(NAME test_kitti_fuzz_replay
  SOURCES fuzz_replay_test.cpp
  LIBS slammot_eval)

option(SLAMMOT_FUZZ "Build the libFuzzer target kitti_parsers_fuzz (clang only)" OFF)
if(SLAMMOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLAMMOT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Instrument the parsers themselves: the target compiles the KITTI I/O sources directly rather
  # than linking the uninstrumented slammot_eval.
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  add_executable(kitti_parsers_fuzz kitti_parsers_fuzz.cpp)
  set(SLAMMOT_FUZZ_KITTI_DIR ${PROJECT_SOURCE_DIR}/eval/src/kitti)
  target_sources(kitti_parsers_fuzz PRIVATE
    ${SLAMMOT_FUZZ_KITTI_DIR}/text_table.cpp ${SLAMMOT_FUZZ_KITTI_DIR}/velodyne.cpp
    ${SLAMMOT_FUZZ_KITTI_DIR}/calib.cpp ${SLAMMOT_FUZZ_KITTI_DIR}/poses.cpp
    ${SLAMMOT_FUZZ_KITTI_DIR}/oxts.cpp ${SLAMMOT_FUZZ_KITTI_DIR}/score_calibration.cpp
    ${SLAMMOT_FUZZ_KITTI_DIR}/image_projection.cpp ${SLAMMOT_FUZZ_KITTI_DIR}/detections_file.cpp
    ${PROJECT_SOURCE_DIR}/eval/src/run_paths.cpp)
  # The few core sources the parsers use, instrumented too (linking all of slammot is not needed).
  foreach(core_src angles.cpp box3.cpp conversions.cpp object_class.cpp point_cloud.cpp se3.cpp)
    target_sources(kitti_parsers_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/slammot/src/core/${core_src})
  endforeach()
  target_include_directories(kitti_parsers_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/eval/include
                             ${PROJECT_SOURCE_DIR}/slammot/include)
  target_compile_options(kitti_parsers_fuzz PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
  target_link_options(kitti_parsers_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(kitti_parsers_fuzz PRIVATE Eigen3::Eigen)
  slammot_set_warnings(kitti_parsers_fuzz)
endif()
