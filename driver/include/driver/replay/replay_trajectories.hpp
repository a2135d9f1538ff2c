#pragma once
// Beside the replay's `<method>/poses/<seq>.txt` (KITTI odometry layout, LiDAR frame): the same
// poses as TUM (`<seq>.tum`, for `evo_ape tum`) and `FRAME.txt` naming the frame, so nobody
// compares them with KITTI's camera-frame odometry poses unconverted.

#include <optional>
#include <vector>

#include "driver/replay/kitti_replay.hpp"

namespace slammot::driver {

/// ATE of each sequence's `estimate` against its inputs' T_world_ego with the known start (the
/// first estimated pose put on the first given one, nothing fitted: results.json's ate_rmse of
/// `slammot run`), pooled over the frames of all sequences (RMSE of all errors, mean, max).
/// Empty when a sequence has no given poses.
std::optional<eval::AteResult> replayAte(
    const std::vector<KittiSequenceInput>& inputs,
    const std::vector<std::vector<Eigen::Isometry3d>>& estimate);

/// Writes `<seq>.tum` per sequence and FRAME.txt into every method's poses folder.
void writeReplayTrajectories(const KittiReplayConfig& config, const KittiReplayResult& result);

}  // namespace slammot::driver
