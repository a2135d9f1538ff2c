#include "slammot/tracking/prediction_gate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "slammot/core/angles.hpp"
#include "slammot/factors/ego_pose_block.hpp"
#include "slammot/tracking/detection_covariance.hpp"

namespace slammot {
namespace {

/// Maps a covariance of (x, y, z, yaw) in the ego frame of T_world_ego into the world frame.
Eigen::Matrix4d egoToWorld(const Eigen::Isometry3d& T_world_ego, const Eigen::Matrix4d& C_ego) {
  Eigen::Matrix4d R4 = Eigen::Matrix4d::Identity();
  R4.topLeftCorner<3, 3>() = T_world_ego.linear();
  return R4 * C_ego * R4.transpose();
}

/// Eigenvalues of the xy block clamped to max_var (the block's principal axes kept).
void capHorizontal(Eigen::Matrix4d& P, double max_var) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(P.topLeftCorner<2, 2>());
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMin(max_var);
  P.topLeftCorner<2, 2>() = es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

GateSigmaCaps gateSigmaCaps(const ClassModel& model, double tau_s) {
  const double half_tau2 = 0.5 * std::max(tau_s, 0.0) * std::max(tau_s, 0.0);
  return {model.prediction_gate_max_sigma_m + model.prediction_gate_accel_along_mps2 * half_tau2,
          model.prediction_gate_max_sigma_m + model.prediction_gate_accel_across_mps2 * half_tau2};
}

Eigen::Matrix4d ctrvPredictionCovariance(const CtrvNoiseConfig& noise, double tau_s,
                                         double speed_mps, double yaw_rad,
                                         const GateSigmaCaps& caps) {
  const double tau = std::max(tau_s, 0.0);
  const double q_xy = noise.sigma_xy_m_per_sqrt_s * noise.sigma_xy_m_per_sqrt_s;
  const double q_z = noise.sigma_z_m_per_sqrt_s * noise.sigma_z_m_per_sqrt_s;
  const double q_yaw = noise.sigma_yaw_rad_per_sqrt_s * noise.sigma_yaw_rad_per_sqrt_s;
  const double q_v = noise.sigma_v_mps_per_sqrt_s * noise.sigma_v_mps_per_sqrt_s;
  const double q_omega = noise.sigma_omega_radps_per_sqrt_s * noise.sigma_omega_radps_per_sqrt_s;
  const double tau3 = tau * tau * tau;
  const double tau5 = tau3 * tau * tau;
  const double along = std::min(q_xy * tau + q_v * tau3 / 3.0, caps.along_m * caps.along_m);
  const double across =
      std::min(q_xy * tau + speed_mps * speed_mps * (q_yaw * tau3 / 3.0 + q_omega * tau5 / 20.0),
               caps.across_m * caps.across_m);
  const Eigen::Vector2d h(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d n(-h.y(), h.x());
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P.topLeftCorner<2, 2>() = along * h * h.transpose() + across * n * n.transpose();
  P(2, 2) = q_z * tau;
  P(3, 3) = q_yaw * tau + q_omega * tau3 / 3.0;
  return P;
}

Eigen::Matrix4d cvPredictionCovariance(const CtrvNoiseConfig& noise, double tau_s,
                                       const GateSigmaCaps& caps) {
  const double tau = std::max(tau_s, 0.0);
  const double q_xy = noise.sigma_xy_m_per_sqrt_s * noise.sigma_xy_m_per_sqrt_s;
  const double q_v = noise.sigma_v_mps_per_sqrt_s * noise.sigma_v_mps_per_sqrt_s;
  const double cap = std::max(caps.along_m, caps.across_m);
  const double horizontal = std::min(q_xy * tau + q_v * tau * tau * tau / 3.0, cap * cap);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = P(1, 1) = horizontal;
  P(2, 2) = noise.sigma_z_m_per_sqrt_s * noise.sigma_z_m_per_sqrt_s * tau;
  P(3, 3) = noise.sigma_yaw_rad_per_sqrt_s * noise.sigma_yaw_rad_per_sqrt_s * tau;
  return P;
}

Eigen::Matrix4d trackPriorCovariance(const TrackerConfig& config, const Track& track) {
  const ObjectNode& n = track.current();
  const double tau_s = n.stamp_s - track.last_update_stamp_s;
  const ClassModel& model = config.model(track.cls);
  const GateSigmaCaps caps = gateSigmaCaps(model, tau_s);
  Eigen::Matrix4d P =
      track.P_post_world +
      (model.constant_velocity_motion
           ? cvPredictionCovariance(model.process_noise, tau_s, caps)
           : ctrvPredictionCovariance(model.process_noise, tau_s, n.velocity[0], n.pose[3], caps));
  const double max_sigma_m = std::max(caps.along_m, caps.across_m);
  capHorizontal(P, max_sigma_m * max_sigma_m);
  return P;
}

Eigen::Matrix4d detectionCovarianceWorld(const TrackerConfig& config,
                                         const Detection& detection_ego, const double* ego_block) {
  return egoToWorld(
      fromEgoPoseBlock(ego_block),
      detectionCovariance(config, detection_ego.cls, detection_ego.box_sensor.center_m,
                          detection_ego.confidence));
}

Eigen::Matrix4d fusedCovariance(const Eigen::Matrix4d& P_prior, const Eigen::Matrix4d& Sigma) {
  const Eigen::Matrix4d info = P_prior.inverse() + Sigma.inverse();
  return info.inverse();
}

double detectorNoiseTrace(const TrackerConfig& config, ObjectClass cls) {
  const DetectionNoiseConfig& n = config.model(cls).detection_noise;
  return n.sigma_along_ray_m * n.sigma_along_ray_m + n.sigma_across_ray_m * n.sigma_across_ray_m +
         n.sigma_z_m * n.sigma_z_m + n.sigma_yaw_rad * n.sigma_yaw_rad;
}

double predictionGateScale(const TrackerConfig& config, const Track& track) {
  const double c_gate = config.confidence.use_prediction_confidence
                            ? std::max(track.c_hat, config.gate.prediction_gate_min_c_pre)
                            : 1.0;
  return 1.001 * config.gate.prediction_gate_chi2 / c_gate;  // 1.001: rounding margin
}

double predictionGateCost(const TrackerConfig& config, const Track& track,
                          const Detection& detection_ego, const double* ego_block) {
  if (track.misses > config.model(track.cls).max_reported_misses &&
      detection_ego.confidence < config.gate.revival_min_confidence)
    return std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d T_world_ego = fromEgoPoseBlock(ego_block);
  const Eigen::Matrix3d R = T_world_ego.linear();
  const double ego_yaw = std::atan2(R(1, 0), R(0, 0));
  const ObjectNode& n = track.current();
  // Innovation in the ego frame, where Gamma is defined (along/across the sensor ray).
  Eigen::Vector4d e;
  e.head<3>() = R.transpose() *
                    (Eigen::Vector3d(n.pose[0], n.pose[1], n.pose[2]) - T_world_ego.translation()) -
                detection_ego.box_sensor.center_m;
  double yaw_err = angleDiff(n.pose[3], detection_ego.box_sensor.yaw_rad + ego_yaw);
  if (config.lifecycle.correct_yaw_flips && std::abs(yaw_err) > M_PI / 2.0) {
    yaw_err = angleDiff(yaw_err, M_PI);
  }
  e(3) = yaw_err;
  Eigen::Matrix4d R4 = Eigen::Matrix4d::Identity();
  R4.topLeftCorner<3, 3>() = R.transpose();
  const Eigen::Matrix4d S = detectorBaseCovariance(config.model(detection_ego.cls).detection_noise,
                                                   detection_ego.box_sensor.center_m) +
                            R4 * trackPriorCovariance(config, track) * R4.transpose();
  const double d2 = e.dot(Eigen::LLT<Eigen::Matrix4d>(S).solve(e));
  const double c_gate = config.confidence.use_prediction_confidence
                            ? std::max(track.c_hat, config.gate.prediction_gate_min_c_pre)
                            : 1.0;
  return c_gate * d2 - 2.0 * std::log(std::clamp(detection_ego.confidence, 1e-6, 1.0));  // Eq. 7'
}

}  // namespace slammot
