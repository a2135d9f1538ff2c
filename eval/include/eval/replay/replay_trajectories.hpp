#pragma once
// Beside the replay's `<method>/poses/<seq>.txt` (KITTI odometry layout, LiDAR frame): the same
// poses as TUM (`<seq>.tum`, for `evo_ape tum`) and `FRAME.txt` naming the frame, so nobody
// compares them with KITTI's camera-frame odometry poses unconverted.

#include "eval/replay/kitti_replay.hpp"

namespace slammot::eval {

/// Writes `<seq>.tum` per sequence and FRAME.txt into every method's poses folder.
void writeReplayTrajectories(const KittiReplayConfig& config, const KittiReplayResult& result);

}  // namespace slammot::eval
