# Fuzzing of every reader (KITTI scans, calibration, poses, oxts, detections, labels/results,
# seqmaps, score-calibration spec, scenario YAML). The replay test (seeded mutations over
# corpus/<reader>/) always builds and runs; the libFuzzer targets need clang (scripts/fuzz, which
# builds them in build-fuzz/; see README.md).
slammot_add_test(NAME test_kitti_fuzz_replay
  SOURCES fuzz_replay_test.cpp
  LIBS slammot_eval slammot_sim)

option(SLAMMOT_FUZZ "Build the libFuzzer targets fuzz_<reader> (clang only)" OFF)
if(SLAMMOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SLAMMOT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(yaml-cpp REQUIRED)
  set(SLAMMOT_FUZZ_FLAGS -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=undefined)
  # The readers themselves are instrumented: an own library from their sources rather than the
  # uninstrumented slammot_eval/slammot_sim (yaml-cpp stays the system's, uninstrumented).
  set(K ${PROJECT_SOURCE_DIR}/eval/src/kitti)
  set(S ${PROJECT_SOURCE_DIR}/sim/src)
  add_library(slammot_fuzz_readers STATIC
    ${K}/text_table.cpp ${K}/plausibility.cpp ${K}/input_warnings.cpp ${K}/velodyne.cpp
    ${K}/calib.cpp ${K}/poses.cpp ${K}/oxts.cpp ${K}/score_calibration.cpp
    ${K}/image_projection.cpp ${K}/detections_file.cpp ${K}/tracking_file.cpp
    ${PROJECT_SOURCE_DIR}/eval/src/run_paths.cpp
    ${S}/scenario/sumo_xml.cpp ${S}/scenario/block_buildings.cpp ${S}/scenario/street_furniture.cpp
    ${S}/scenario/scenario_loader.cpp ${S}/scenario/text_file.cpp ${S}/scenario/yaml_keys.cpp
    ${S}/lidar/lidar_config.cpp ${S}/lidar/lidar_yaml.cpp)
  foreach(core_src angles.cpp box3.cpp conversions.cpp object_class.cpp point_cloud.cpp se3.cpp)
    target_sources(slammot_fuzz_readers PRIVATE ${PROJECT_SOURCE_DIR}/slammot/src/core/${core_src})
  endforeach()
  target_include_directories(slammot_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/eval/include
                             ${PROJECT_SOURCE_DIR}/sim/include ${PROJECT_SOURCE_DIR}/slammot/include
                             ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(slammot_fuzz_readers PUBLIC SLAMMOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(slammot_fuzz_readers PUBLIC ${SLAMMOT_FUZZ_FLAGS})
  target_link_options(slammot_fuzz_readers PUBLIC -fsanitize=address,undefined)
  target_link_libraries(slammot_fuzz_readers PUBLIC Eigen3::Eigen yaml-cpp)

  set(SLAMMOT_FUZZ_READERS velodyne:kVelodyne calib:kCalib poses:kPoses oxts:kOxts
      detections_ab3dmot:kDetectionsAb3dmot detections_kitti:kDetectionsKitti labels:kLabels
      results:kResults seqmap:kSeqmap score_spec:kScoreSpec)
  foreach(pair ${SLAMMOT_FUZZ_READERS})
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 name)
    list(GET parts 1 enumerator)
    add_executable(fuzz_${name} reader_fuzz.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE SLAMMOT_FUZZ_READER=${enumerator})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE slammot_fuzz_readers)
  endforeach()
  add_executable(fuzz_scenario_yaml scenario_fuzz.cpp)
  target_link_options(fuzz_scenario_yaml PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_scenario_yaml PRIVATE slammot_fuzz_readers)
  add_custom_target(fuzz_all DEPENDS fuzz_scenario_yaml)
  foreach(pair ${SLAMMOT_FUZZ_READERS})
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 name)
    add_dependencies(fuzz_all fuzz_${name})
  endforeach()
endif()
