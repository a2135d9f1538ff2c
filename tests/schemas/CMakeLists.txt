# docs/schemas against real outputs of slammot run / kitti / eval (needs python3-jsonschema,
# scripts/install-deps; about 30 s: a 6-frame smoke run, export, two replays, eval).
add_test(NAME test_json_schemas
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schemas.py
          --slammot $<TARGET_FILE:slammot_cli> --schemas ${PROJECT_SOURCE_DIR}/docs/schemas
          --work ${CMAKE_CURRENT_BINARY_DIR}/schema_outputs)
set_tests_properties(test_json_schemas PROPERTIES LABELS integration TIMEOUT 300)
