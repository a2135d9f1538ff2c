#pragma once
// Ego trajectory errors on slammot::Trajectory (poses paired by index): ATE unaligned (both
// trajectories expressed from their first pose, i.e. a known start) and SE(3)-aligned (Umeyama,
// no scale); RPE per frame and KITTI-odometry style over 100..800 m segments.

#include <vector>

#include "slammot/core/trajectory.hpp"

namespace slammot::eval {

struct AteResult {
  double mean_m = 0.0, rmse_m = 0.0, max_m = 0.0;
  int num_poses = 0;
};

struct TrajectoryErrorConfig {
  int rpe_delta_frames = 1;  ///< Frame step of the per-frame RPE.
  std::vector<double> segment_lengths_m = {100, 200, 300, 400, 500, 600, 700, 800};
  int segment_step_frames = 10;  ///< First frames of KITTI segments are this far apart.
};

struct TrajectoryErrorResult {
  AteResult ate;                  ///< Unaligned, from the shared first pose.
  AteResult ate_aligned;          ///< After the least-squares SE(3) alignment.
  double rpe_trans_rmse_m = 0.0;  ///< Per `rpe_delta_frames`.
  double rpe_rot_rmse_deg = 0.0;
  double rpe_trans_mean_m = 0.0;
  double rpe_rot_mean_deg = 0.0;
  /// KITTI odometry: mean over segments of translation error / length (in %, i.e. m per 100 m)
  /// and rotation error / length (deg per 100 m); 0 with num_segments 0 when the path is shorter.
  double kitti_trans_pct = 0.0;
  double kitti_rot_deg_per_100m = 0.0;
  int num_segments = 0;
};

/// Throws std::invalid_argument when the sizes differ, either is empty, or a pose is not valid.
TrajectoryErrorResult evaluateTrajectory(const Trajectory& gt, const Trajectory& estimate,
                                         const TrajectoryErrorConfig& config = {});

/// ATE of `estimate` against `gt` after applying `T_gt_est` to every estimated pose.
AteResult absoluteTrajectoryError(const Trajectory& gt, const Trajectory& estimate,
                                  const Eigen::Isometry3d& T_gt_est);
/// Least-squares rigid transform taking the estimated positions onto the ground-truth ones.
Eigen::Isometry3d alignUmeyamaSE3(const Trajectory& gt, const Trajectory& estimate);

}  // namespace slammot::eval
