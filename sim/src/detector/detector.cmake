# Detector emulator (issue 4): profiles, YAML edge, emulator, stream statistics.
target_sources(slammot_sim PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/detector_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detector_profile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/class_profiles.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detector_config_yaml.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detector_emulator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/false_positives.cpp
  ${CMAKE_CURRENT_LIST_DIR}/persistent_false_positives.cpp
  ${CMAKE_CURRENT_LIST_DIR}/persistent_fp_yaml.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detector_stats.cpp)
