# The output-folder lifecycle of every command (refuse, --force, running/complete marker).
target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/run_folder.cpp)
# SIGINT/SIGTERM: a flag the frame and job loops poll.
target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/stop_signal.cpp)
