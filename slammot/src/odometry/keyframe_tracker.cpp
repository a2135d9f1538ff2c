#include "slammot/odometry/keyframe_tracker.hpp"

#include "slammot/core/se3.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"

namespace slammot {
namespace {

/// C_prev carried over T_step (right perturbations) plus C_step, symmetrised.
Matrix6d compose(const Matrix6d& prev, const Eigen::Isometry3d& T_step, const Matrix6d& step) {
  const Matrix6d ad = adjointSE3(T_step.inverse());
  const Matrix6d c = ad * prev * ad.transpose() + step;
  return 0.5 * (c + c.transpose());
}

}  // namespace

void KeyframeTracker::startChain(const Eigen::Isometry3d& T_world_ego, double stamp_s,
                                 bool may_be_keyframe, OdometryResult* result) {
  // No keyframe yet: only a registered scan can start the chain.
  T_world_prev_ = T_world_ego;
  result->is_keyframe = may_be_keyframe;
  result->keyframe_index = may_be_keyframe ? 0 : -1;
  result->T_prevkf_kf.setIdentity();
  result->covariance_prevkf_kf.setZero();
  result->T_kf_ego.setIdentity();
  result->covariance_kf_ego.setZero();
  result->calibrated_covariance_prevkf_kf.setZero();
  result->calibrated_covariance_kf_ego.setZero();
  if (may_be_keyframe) {
    num_keyframes_ = 1;
    T_world_kf_ = T_world_ego;
    T_world_registered_ = T_world_ego;
    kf_stamp_s_ = stamp_s;
    cov_kf_ego_.setZero();
    calibrated_cov_kf_ego_.setZero();
    calibrated_cov_registered_.setZero();
  }
}

void KeyframeTracker::addFrame(const Eigen::Isometry3d& T_world_ego,
                               const Matrix6d& step_covariance,
                               const Matrix6d& calibrated_step_covariance, double stamp_s,
                               bool may_be_keyframe, OdometryResult* result) {
  if (num_keyframes_ == 0) return startChain(T_world_ego, stamp_s, may_be_keyframe, result);
  const Matrix6d cov = compose(cov_kf_ego_, T_world_prev_.inverse() * T_world_ego, step_covariance);
  // A registered scan is placed against the map, not against the previous scan: its calibrated
  // step starts from the last registered scan, so the error of a predicted scan in between
  // (which this registration corrects) does not stay in the chain.
  const Matrix6d calibrated =
      may_be_keyframe
          ? compose(calibrated_cov_registered_, T_world_registered_.inverse() * T_world_ego,
                    calibrated_step_covariance)
          : compose(calibrated_cov_kf_ego_, T_world_prev_.inverse() * T_world_ego,
                    calibrated_step_covariance);
  const Eigen::Isometry3d T_kf_ego = T_world_kf_.inverse() * T_world_ego;
  T_world_prev_ = T_world_ego;
  if (may_be_keyframe) T_world_registered_ = T_world_ego;

  const bool far = T_kf_ego.translation().norm() >= criteria_.distance_m ||
                   rotationAngle(T_kf_ego) >= criteria_.angle_rad;
  const bool late =
      criteria_.max_interval_s > 0.0 && stamp_s - kf_stamp_s_ >= criteria_.max_interval_s;
  const bool keyframe = may_be_keyframe && (far || late);
  result->is_keyframe = keyframe;
  result->keyframe_index = keyframe ? num_keyframes_++ : num_keyframes_ - 1;
  result->T_prevkf_kf = keyframe ? T_kf_ego : Eigen::Isometry3d::Identity();
  result->covariance_prevkf_kf = keyframe ? cov : Matrix6d::Zero();
  result->calibrated_covariance_prevkf_kf = keyframe ? calibrated : Matrix6d::Zero();
  result->T_kf_ego = keyframe ? Eigen::Isometry3d::Identity() : T_kf_ego;
  result->covariance_kf_ego = keyframe ? Matrix6d::Zero() : cov;
  result->calibrated_covariance_kf_ego = keyframe ? Matrix6d::Zero() : calibrated;
  cov_kf_ego_ = result->covariance_kf_ego;
  calibrated_cov_kf_ego_ = result->calibrated_covariance_kf_ego;
  if (may_be_keyframe) calibrated_cov_registered_ = calibrated_cov_kf_ego_;
  if (keyframe) {
    T_world_kf_ = T_world_ego;
    kf_stamp_s_ = stamp_s;
  }
}

}  // namespace slammot
