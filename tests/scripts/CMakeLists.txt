# scripts/slurm-sweep run locally with SLURM_ARRAY_TASK_ID set (two 4-frame smoke runs, ~10 s).
add_test(NAME test_slurm_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:slammot_cli>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep)
set_tests_properties(test_slurm_sweep PROPERTIES LABELS integration TIMEOUT 300)
