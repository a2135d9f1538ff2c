#pragma once
// A loaded KITTI tracking sequence as the run loop's FrameSource (frame_source.hpp), so the replay
// feeds the same lockstep loop and method runners as the simulator. No ground truth: the KITTI
// devkit scores the result files afterwards.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "driver/replay/kitti_sequence.hpp"
#include "driver/run/frame_source.hpp"
#include "driver/run/method_runner.hpp"

namespace slammot::driver {

/// Frame f at t = f * frame_period_s with its detections; with `with_scans` also its velodyne
/// scan (and per-point times when the sequence has them), read as the frame is pulled. The
/// sequence must outlive the source.
std::unique_ptr<FrameSource> makeKittiFrameSource(const KittiSequenceInput& sequence,
                                                  bool with_scans, double frame_period_s);

/// The sequence's given ego poses (identity for every frame when it has none: tracking in the
/// sensor frame) as the shared pose stage of tracking-only replays.
std::unique_ptr<PoseStage> makeGivenPoseStage(const std::vector<Eigen::Isometry3d>& T_world_ego);

}  // namespace slammot::driver
