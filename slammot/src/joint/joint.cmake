# Joint area of the core (issue 7): the tightly coupled ego-object factor graph. The pipeline is
# in pipeline/, the cost functions in factors/.
target_sources(slammot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/batch_history.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dynamic_boxes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego_covariance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego_covariance_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego_keyframe_window.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego_prediction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ego_trust.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/marginalization.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solve_guard.cpp
)
