# The product layer: run driver outputs, atomic writes, sweep jobs and merge, CLI errors.
slammot_add_test(NAME test_driver
  SOURCES
    class_scores_test.cpp
    cli_errors_test.cpp
    core_settings_test.cpp
    hostile_input_test.cpp
    driver_test_stream.cpp
    flood_watch_test.cpp
    junit_xml_test.cpp
    process_pool_test.cpp
    results_json_test.cpp
    run_folder_test.cpp
    run_outputs_test.cpp
    static_map_pcd_test.cpp
    sweep_test.cpp
    trajectory_files_test.cpp
    yaml_overrides_test.cpp
  LIBS slammot_driver
  LABELS unit)
add_dependencies(test_driver slammot_cli)
target_compile_definitions(test_driver PRIVATE SLAMMOT_CLI_PATH="$<TARGET_FILE:slammot_cli>")

# Renders report.html with matplotlib from a synthetic run (a few seconds of Python).
slammot_add_test(NAME test_driver_report
  SOURCES report_test.cpp driver_test_stream.cpp
  LIBS slammot_driver
  LABELS integration)

# A short real run through the CLI: its TUM trajectories read back give results.json's ATE.
slammot_add_test(NAME test_driver_trajectories
  SOURCES trajectory_ate_test.cpp driver_test_stream.cpp
  LIBS slammot_driver
  LABELS integration)
add_dependencies(test_driver_trajectories slammot_cli)
target_compile_definitions(test_driver_trajectories PRIVATE
  SLAMMOT_CLI_PATH="$<TARGET_FILE:slammot_cli>")

# Verdicts through the binary on smoke: `check` (the committed figures, then a tightened copy)
# and `bench`'s target marks.
slammot_add_test(NAME test_driver_check
  SOURCES check_test.cpp bench_verdict_test.cpp driver_test_stream.cpp
  LIBS slammot_driver
  LABELS integration)
add_dependencies(test_driver_check slammot_cli)
target_compile_definitions(test_driver_check PRIVATE SLAMMOT_CLI_PATH="$<TARGET_FILE:slammot_cli>")
