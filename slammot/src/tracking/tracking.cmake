# Tracking area of the core (issue 6): CTRV, confidences, max-mixture factor graph, baselines.
target_sources(slammot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ab3dmot_tracker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/association_rounds.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ctrv.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detection_covariance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/duplicate_tracks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fixed_lag_output.cpp
  ${CMAKE_CURRENT_LIST_DIR}/factor_graph_tracker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hungarian.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/prediction_confidence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/prediction_gate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/track.cpp
  ${CMAKE_CURRENT_LIST_DIR}/track_management.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_config_validation.cpp
)
