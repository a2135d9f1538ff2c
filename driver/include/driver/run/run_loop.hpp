#pragma once
// The lockstep loop: each frame is pulled from the source once and fed to every method.

#include <functional>
#include <memory>
#include <vector>

#include "driver/run/frame_source.hpp"
#include "driver/run/method_runner.hpp"
#include "driver/run/run_record.hpp"

namespace slammot::driver {

/// Called after every frame with (frames done, expected total).
using ProgressFn = std::function<void(int, int)>;

/// Runs `runners` over `source` (at most `max_frames` frames when > 0). `poses` may be null
/// when no runner uses shared poses. With `parallel` the methods of one frame run on TBB worker
/// threads (each runner is independent; results do not depend on it). Throws with the frame
/// index on a failing stage.
RunRecord runLockstep(FrameSource& source, PoseStage* poses,
                      std::vector<std::unique_ptr<MethodRunner>>& runners, int max_frames,
                      const ProgressFn& progress = {}, bool parallel = true);

}  // namespace slammot::driver
