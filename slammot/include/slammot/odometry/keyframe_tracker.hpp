#pragma once
// Keyframe selection by travel / rotation / time, and the relative odometry with its covariance
// for the joint graph's odometry factor (paper Eq. 9).
//
// Per-frame covariances are composed along the chain with right perturbations: for
// T_kf_cur = T_kf_prev * T_step, delta_cur = Ad(T_step^-1) delta_prev + delta_step, so
//   C_cur = Ad(T_step^-1) C_prev Ad(T_step^-1)^T + C_step.
// The calibrated covariance (OdometryResult::calibrated_*) composes a registered scan's step from
// the last registered scan instead of the previous scan (the registration is map-referenced).

#include <Eigen/Geometry>

#include "slammot/odometry/odometry_result.hpp"

namespace slammot {

struct KeyframeCriteria {
  double distance_m = 1.0;
  double angle_rad = 0.1745;
  double max_interval_s = 2.0;  ///< 0 = off.
};

class KeyframeTracker {
 public:
  explicit KeyframeTracker(const KeyframeCriteria& criteria) : criteria_(criteria) {}

  /// Adds the pose of the next scan with the covariance of its step from the previous scan (and
  /// the same under the calibrated model, composed alike into the calibrated_* fields).
  /// Only `may_be_keyframe` scans (registered ones) can become keyframes; the first such scan is
  /// keyframe 0. Fills the keyframe fields of `result`.
  void addFrame(const Eigen::Isometry3d& T_world_ego, const Matrix6d& step_covariance,
                const Matrix6d& calibrated_step_covariance, double stamp_s, bool may_be_keyframe,
                OdometryResult* result);

  int numKeyframes() const { return num_keyframes_; }

 private:
  void startChain(const Eigen::Isometry3d& T_world_ego, double stamp_s, bool may_be_keyframe,
                  OdometryResult* result);

  KeyframeCriteria criteria_;
  int num_keyframes_ = 0;
  Eigen::Isometry3d T_world_prev_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_kf_ = Eigen::Isometry3d::Identity();
  double kf_stamp_s_ = 0.0;
  Matrix6d cov_kf_ego_ = Matrix6d::Zero();  // covariance of T_kf_prev (the last added scan)
  Matrix6d calibrated_cov_kf_ego_ = Matrix6d::Zero();
  /// The last registered scan (its pose and calibrated covariance relative to the keyframe).
  Eigen::Isometry3d T_world_registered_ = Eigen::Isometry3d::Identity();
  Matrix6d calibrated_cov_registered_ = Matrix6d::Zero();
};

}  // namespace slammot
