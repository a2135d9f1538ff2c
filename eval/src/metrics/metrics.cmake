# Evaluation metrics (CLEAR MOT, HOTA, sAMOTA, trajectory, per-object, ID recovery) and the KITTI
# protocol on top of them. Absolute paths, so the list works wherever it is included from.
target_sources(slammot_eval PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/clear_mot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hota.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hungarian.cpp
  ${CMAKE_CURRENT_LIST_DIR}/id_recovery.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kitti_protocol.cpp
  ${CMAKE_CURRENT_LIST_DIR}/metrics_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mot_sequence.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_errors.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recall_sweep.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trajectory_error.cpp
)
