# The run driver: lockstep loop over the simulated stream, method runners, scoring, run folder.
target_sources(slammot_driver PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/core_setting_fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/core_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/edit_distance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/eval_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/known_start.cpp
  ${CMAKE_CURRENT_LIST_DIR}/method_evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/method_names.cpp
  ${CMAKE_CURRENT_LIST_DIR}/flood_watch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/method_runners.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_stages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/progress_bar.cpp
  ${CMAKE_CURRENT_LIST_DIR}/resolved_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/results_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/results_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_command.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_loop.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_outputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_tables.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_frame_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trajectory_outputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/yaml_overrides.cpp)
