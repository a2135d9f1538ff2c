#include "slammot/odometry/keyframe_tracker.hpp"

#include "slammot/core/se3.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"

namespace slammot {

void KeyframeTracker::addFrame(const Eigen::Isometry3d& T_world_ego,
                               const Matrix6d& step_covariance, double stamp_s,
                               bool may_be_keyframe, OdometryResult* result) {
  if (num_keyframes_ == 0) {
    // No keyframe yet: only a registered scan can start the chain.
    has_previous_ = true;
    T_world_prev_ = T_world_ego;
    result->is_keyframe = may_be_keyframe;
    result->keyframe_index = may_be_keyframe ? 0 : -1;
    result->T_prevkf_kf.setIdentity();
    result->covariance_prevkf_kf.setZero();
    result->T_kf_ego.setIdentity();
    result->covariance_kf_ego.setZero();
    if (may_be_keyframe) {
      num_keyframes_ = 1;
      T_world_kf_ = T_world_ego;
      kf_stamp_s_ = stamp_s;
      cov_kf_ego_.setZero();
    }
    return;
  }
  const Eigen::Isometry3d T_step = T_world_prev_.inverse() * T_world_ego;
  const Matrix6d ad = adjointSE3(T_step.inverse());
  Matrix6d cov = ad * cov_kf_ego_ * ad.transpose() + step_covariance;
  cov = 0.5 * (cov + cov.transpose());
  const Eigen::Isometry3d T_kf_ego = T_world_kf_.inverse() * T_world_ego;
  T_world_prev_ = T_world_ego;

  const bool far = T_kf_ego.translation().norm() >= criteria_.distance_m ||
                   rotationAngle(T_kf_ego) >= criteria_.angle_rad;
  const bool late =
      criteria_.max_interval_s > 0.0 && stamp_s - kf_stamp_s_ >= criteria_.max_interval_s;
  if (may_be_keyframe && (far || late)) {
    result->is_keyframe = true;
    result->keyframe_index = num_keyframes_++;
    result->T_prevkf_kf = T_kf_ego;
    result->covariance_prevkf_kf = cov;
    result->T_kf_ego.setIdentity();
    result->covariance_kf_ego.setZero();
    T_world_kf_ = T_world_ego;
    kf_stamp_s_ = stamp_s;
    cov_kf_ego_.setZero();
    return;
  }
  result->is_keyframe = false;
  result->keyframe_index = num_keyframes_ - 1;
  result->T_prevkf_kf.setIdentity();
  result->covariance_prevkf_kf.setZero();
  result->T_kf_ego = T_kf_ego;
  result->covariance_kf_ego = cov;
  cov_kf_ego_ = cov;
}

}  // namespace slammot
