# `slammot eval`: KITTI-format results scored by slammot_eval's devkit/TrackEval protocol.
target_sources(slammot_driver PRIVATE ${CMAKE_CURRENT_LIST_DIR}/eval_command.cpp)
