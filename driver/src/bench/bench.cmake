# `slammot bench`: the simulator's per-stage cost per frame (docs/targets.md).
target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/bench_command.cpp)
