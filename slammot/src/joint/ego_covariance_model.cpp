#include "slammot/joint/ego_covariance_model.hpp"

#include "slammot/core/se3.hpp"
#include "slammot/joint/ego_covariance.hpp"
#include "slammot/odometry/scan_to_map_icp.hpp"

namespace slammot {

Matrix6d driftIncrement(const JointConfig& c, const Eigen::Isometry3d& T_prevkf_kf,
                        const Matrix6d& calibrated_step_covariance) {
  const double d = T_prevkf_kf.translation().norm();
  const double h = c.covariance_drift_horizontal_m * c.covariance_drift_horizontal_m * d;
  const double tilt = c.covariance_drift_tilt_rad * c.covariance_drift_tilt_rad * d;
  Vector6d v;
  v << h, h, c.covariance_drift_vertical_m * c.covariance_drift_vertical_m * d, tilt, tilt,
      c.covariance_drift_yaw_rad * c.covariance_drift_yaw_rad * d;
  Matrix6d Q = v.asDiagonal();
  if (calibrated_step_covariance.allFinite()) Q += calibrated_step_covariance;
  return Q;
}

Matrix6d composeCovariance(const Matrix6d& prev, const Eigen::Isometry3d& T_step,
                           const Matrix6d& step) {
  const Matrix6d ad = adjointSE3(T_step.inverse());
  const Matrix6d c = ad * prev * ad.transpose() + step;
  return 0.5 * (c + c.transpose());
}

Matrix6d egoToBlockTangent(const Matrix6d& covariance_ego, const Eigen::Isometry3d& T_world_ego) {
  // T exp([rho; phi]) = (t + R rho, exp(R phi) R) to first order, and the block's rotation
  // tangent is half of the world-frame rotation vector.
  Matrix6d J = Matrix6d::Zero();
  J.topLeftCorner<3, 3>() = T_world_ego.linear();
  J.bottomRightCorner<3, 3>() = 0.5 * T_world_ego.linear();
  const Matrix6d P = J * covariance_ego * J.transpose();
  return 0.5 * (P + P.transpose());
}

Matrix6d keyframeCovarianceTerm(const JointConfig& c, const Matrix6d& registration_covariance,
                                const Eigen::Isometry3d& T_prevkf_kf,
                                const Eigen::Isometry3d& T_world_ego) {
  const double angle = rotationAngle(T_prevkf_kf);
  const double t = c.covariance_turn_translation_m * c.covariance_turn_translation_m * angle;
  Vector6d turn;
  turn << t, t, 0.0, 0.0, 0.0, c.covariance_turn_yaw_rad * c.covariance_turn_yaw_rad * angle;
  Matrix6d K = turn.asDiagonal();
  if (registration_covariance.allFinite()) K += c.covariance_scan_scale * registration_covariance;
  return egoToBlockTangent(K, T_world_ego);
}

std::optional<Matrix6d> MapReferencedCovariance::add(const OdometryResult& odo) {
  if (!odo.is_keyframe || !isValidPose(odo.T_world_ego)) return std::nullopt;
  // The step from the previous keyframe's absolute pose, so that a broken odometry chain still has
  // one; the odometry's calibrated step covariance only where it is that step.
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  if (T_world_kf_) {
    step = T_world_kf_->inverse() * odo.T_world_ego;
    const bool chained = odo.keyframe_index == last_keyframe_index_ + 1;
    drift_ = composeCovariance(
        drift_, step,
        driftIncrement(config_, step,
                       chained ? odo.calibrated_covariance_prevkf_kf : Matrix6d::Zero()));
  }
  T_world_kf_ = odo.T_world_ego;
  last_keyframe_index_ = odo.keyframe_index;
  if (!covarianceDue(config_, keyframes_++)) return std::nullopt;
  return egoToBlockTangent(drift_, odo.T_world_ego) +
         keyframeCovarianceTerm(config_, odo.registration_covariance, step, odo.T_world_ego);
}

}  // namespace slammot
