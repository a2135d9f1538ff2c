# cli/: the `slammot` executable (docs/cli.md). main.cpp plus one cmd_<name>.cpp per subcommand,
# each registering itself, declaring its options and calling one slammot_driver function; no
# loops and no headers but driver/, CLI11 and the standard library (tests/purity).
find_package(CLI11 CONFIG REQUIRED)

file(GLOB SLAMMOT_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(slammot_cli main.cpp ${SLAMMOT_CLI_COMMANDS})
set_target_properties(slammot_cli PROPERTIES OUTPUT_NAME slammot
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(slammot_cli PRIVATE slammot_driver CLI11::CLI11)
slammot_set_warnings(slammot_cli)
