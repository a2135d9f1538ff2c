#pragma once
// What the odometry returns per scan.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slammot {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

enum class OdometryStatus {
  kOk,                     ///< Registered; converged to tolerance.
  kFirstScan,              ///< Started the map; pose = initial pose.
  kMaxIterations,          ///< Registered but hit max_iterations; the estimate is still used.
  kEmptyScan,              ///< No usable point (empty, all NaN, out of range, or all dynamic).
  kTooFewCorrespondences,  ///< Map and scan did not overlap enough; pose = prediction.
  kNumericalFailure,       ///< Singular or non-finite system; pose = prediction.
};

/// Covariances are over a right perturbation T * exp([rho; phi]) (translation first, as
/// slammot::expSE3), in the frame of the pose's child (the later keyframe / the ego).
struct OdometryResult {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_world_ego = Eigen::Isometry3d::Identity();  ///< At stamp + reference offset.
  bool converged = false;  ///< True for kOk and kFirstScan; otherwise see status.
  OdometryStatus status = OdometryStatus::kEmptyScan;
  int iterations = 0;      ///< ICP iterations summed over deskew passes.
  int inliers = 0;         ///< Correspondences in the final ICP iteration.
  int points_in = 0;       ///< Points of the input cloud.
  int points_used = 0;     ///< Downsampled static points (the map input).
  int points_dynamic = 0;  ///< Points dropped as inside a dynamic box (downsampled count).
  /// The boxes would have left out more than dynamic_max_removed_fraction: none was dropped.
  bool dynamic_removal_skipped = false;
  double threshold_m = 0.0;  ///< Correspondence distance used.
  double time_ms = 0.0;      ///< Wall time of registerScan.

  bool is_keyframe = false;
  int keyframe_index = -1;  ///< Index of the latest keyframe (this one when is_keyframe); -1: none.
  /// When is_keyframe: relative pose from the previous keyframe to this one and its covariance
  /// (identity / zero for keyframe 0).
  Eigen::Isometry3d T_prevkf_kf = Eigen::Isometry3d::Identity();
  Matrix6d covariance_prevkf_kf = Matrix6d::Zero();
  /// Always: this scan relative to the latest keyframe (for the asynchronous perception factors).
  Eigen::Isometry3d T_kf_ego = Eigen::Isometry3d::Identity();
  Matrix6d covariance_kf_ego = Matrix6d::Zero();
  /// The same two covariances under the calibrated noise model (OdometryConfig::calibrated_*).
  Matrix6d calibrated_covariance_prevkf_kf = Matrix6d::Zero();
  Matrix6d calibrated_covariance_kf_ego = Matrix6d::Zero();
  /// This scan's own s^2 H^-1 of its registration against the map, in the ego frame (zero when
  /// the scan was not registered): the map-referenced part of the reported ego covariance.
  Matrix6d registration_covariance = Matrix6d::Zero();
};

}  // namespace slammot
