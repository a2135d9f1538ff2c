#include "driver/replay/replay_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "eval/kitti/poses.hpp"
#include "eval/run_paths.hpp"
#include "eval/trajectory/tum_file.hpp"

namespace slammot::driver {
namespace {

std::string frameNote(const KittiReplayResult& result, double frame_period_s) {
  return "Ego poses of the replay, one per frame of the sequence (frame i at t = i * " +
         std::to_string(frame_period_s) +
         " s).\n"
         "Frame: the LiDAR (velodyne) frame, x forward, y left, z up: T_world_lidar, 6-DoF, with\n"
         "world = the pipeline's world frame. NOT the camera frame of KITTI odometry poses\n"
         "(those are T_cam0_cami; convert with T_velo = Tr^-1 T_cam Tr before comparing).\n"
         "  <seq>.txt  KITTI odometry layout: row-major 3x4 [R|t] per line\n"
         "  <seq>.tum  TUM RGB-D: t x y z qx qy qz qw\n"
         "Mode: " +
         result.mode + "\n" +
         "Ego poses given: " + (result.ego_source.empty() ? "none" : result.ego_source) + "\n";
}

}  // namespace

std::optional<eval::AteResult> replayAte(
    const std::vector<KittiSequenceInput>& inputs,
    const std::vector<std::vector<Eigen::Isometry3d>>& estimate) {
  if (inputs.empty() || inputs.size() != estimate.size()) return std::nullopt;
  eval::AteResult pooled;
  double squares = 0.0, sum = 0.0;
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    const auto& gt = inputs[s].T_world_ego;
    if (gt.empty() || gt.size() != estimate[s].size()) return std::nullopt;
    const Eigen::Isometry3d T_gt_est = gt.front() * estimate[s].front().inverse();
    const eval::AteResult a = eval::absoluteTrajectoryError(
        eval::toTrajectory(gt), eval::toTrajectory(estimate[s]), T_gt_est);
    squares += a.rmse_m * a.rmse_m * a.num_poses;
    sum += a.mean_m * a.num_poses;
    pooled.max_m = std::max(pooled.max_m, a.max_m);
    pooled.num_poses += a.num_poses;
  }
  if (pooled.num_poses == 0) return std::nullopt;
  pooled.rmse_m = std::sqrt(squares / pooled.num_poses);
  pooled.mean_m = sum / pooled.num_poses;
  return pooled;
}

void writeReplayTrajectories(const KittiReplayConfig& config, const KittiReplayResult& result) {
  for (const MethodReplayResult& m : result.methods) {
    for (std::size_t s = 0; s < m.T_world_ego.size() && s < result.sequences.size(); ++s)
      eval::writeTumTrajectory(m.poses_dir / (result.sequences[s].name + ".tum"),
                               eval::toTrajectory(m.T_world_ego[s], config.frame_period_s));
    eval::writeFileAtomic(m.poses_dir / "FRAME.txt", frameNote(result, config.frame_period_s));
  }
}

}  // namespace slammot::driver
