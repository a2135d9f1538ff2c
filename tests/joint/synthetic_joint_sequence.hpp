#pragma once
// Test support: a synthetic SLAMMOT sequence without a simulator. The ego drives a scripted path;
// the odometry is the true motion with a seeded per-step error (bias + noise) composed along the
// chain exactly as a keyframe odometry would report it (OdometryResult fields: relative pose and
// covariance between keyframes, T_kf_ego for every frame); objects move with constant velocity
// and are detected in the sensor frame with seeded noise.

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "slammot/core/box3.hpp"
#include "slammot/core/detection.hpp"
#include "slammot/core/se3.hpp"
#include "slammot/joint/joint_config.hpp"
#include "slammot/odometry/odometry_result.hpp"

namespace slammot::test {

/// The synthetic odometry reports sigmas (centimetres, mrads per step) above the default ceilings
/// (joint.max_odometry_sigma_*), which would leave the objects little to correct: tests of the
/// coupling itself lift them.
inline void noCeilings(JointConfig& jc) {
  jc.max_odometry_sigma_translation_m = 0.0;
  jc.max_odometry_sigma_rotation_rad = 0.0;
}

struct ConstantVelocityObject {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  double speed_mps = 0.0;
  Box3 boxAt(double t_s) const {
    Box3 b;
    b.center_m = {start_m.x() + speed_mps * t_s * std::cos(yaw_rad),
                  start_m.y() + speed_mps * t_s * std::sin(yaw_rad), 0.8};
    b.length_m = 4.5;
    b.width_m = 1.8;
    b.height_m = 1.6;
    b.yaw_rad = yaw_rad;
    return b;
  }
};

struct JointScenario {
  int frames = 100;
  double dt_s = 0.1;
  double ego_speed_mps = 10.0;  ///< Straight along +x.
  int keyframe_every = 2;       ///< Frames 0, n, 2n, ... are keyframes.
  /// Per-frame odometry error as a right perturbation: mean (bias) and sigma (noise).
  Vector6d step_bias = Vector6d::Zero();
  Vector6d step_sigma = Vector6d::Zero();
  /// Per-frame sigmas the odometry reports (its covariance), composed along the chain.
  Vector6d reported_sigma = (Vector6d() << 0.02, 0.02, 0.02, 0.002, 0.002, 0.002).finished();
  std::vector<ConstantVelocityObject> objects;
  double detection_sigma_m = 0.1;
  double detection_sigma_yaw_rad = 0.02;
  double detection_confidence = 0.95;
  double detection_max_range_m = 70.0;  ///< Objects farther from the ego are not detected.
  unsigned seed = 7;
};

struct JointSequenceFrame {
  OdometryResult odometry;
  std::vector<Detection> detections;  ///< Sensor frame of the true pose.
  Eigen::Isometry3d T_world_ego_true = Eigen::Isometry3d::Identity();
  std::vector<Box3> objects_true;  ///< World frame.
};

inline std::vector<JointSequenceFrame> makeJointSequence(const JointScenario& s) {
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<JointSequenceFrame> out;
  Eigen::Isometry3d T_odom = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_odom_kf = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_true_prev = Eigen::Isometry3d::Identity();
  Matrix6d cov_kf = Matrix6d::Zero();
  const Matrix6d step_cov = s.reported_sigma.cwiseAbs2().asDiagonal();
  int keyframe = -1;
  for (int k = 0; k < s.frames; ++k) {
    const double t = k * s.dt_s;
    JointSequenceFrame f;
    f.T_world_ego_true = Eigen::Isometry3d::Identity();
    f.T_world_ego_true.translation() = Eigen::Vector3d(s.ego_speed_mps * t, 0.0, 0.0);
    if (k > 0) {
      Vector6d err;
      for (int i = 0; i < 6; ++i) err(i) = s.step_bias(i) + s.step_sigma(i) * n01(rng);
      T_odom = T_odom * (T_true_prev.inverse() * f.T_world_ego_true) * expSE3(err);
      cov_kf += step_cov;  // steps along a straight line: the adjoint is near identity
    }
    T_true_prev = f.T_world_ego_true;
    OdometryResult& o = f.odometry;
    o.stamp_s = t;
    o.T_world_ego = T_odom;
    o.converged = true;
    o.status = OdometryStatus::kOk;
    if (k % s.keyframe_every == 0) {
      o.is_keyframe = true;
      o.keyframe_index = ++keyframe;
      o.T_prevkf_kf = keyframe == 0 ? Eigen::Isometry3d::Identity() : T_odom_kf.inverse() * T_odom;
      o.covariance_prevkf_kf = keyframe == 0 ? Matrix6d::Zero() : cov_kf;
      o.calibrated_covariance_prevkf_kf = o.covariance_prevkf_kf;  // the model is the truth's
      T_odom_kf = T_odom;
      cov_kf.setZero();
    } else {
      o.keyframe_index = keyframe;
      o.T_kf_ego = T_odom_kf.inverse() * T_odom;
      o.covariance_kf_ego = cov_kf;
      o.calibrated_covariance_kf_ego = cov_kf;
    }
    for (const ConstantVelocityObject& obj : s.objects) {
      const Box3 truth = obj.boxAt(t);
      f.objects_true.push_back(truth);
      if ((truth.center_m - f.T_world_ego_true.translation()).norm() > s.detection_max_range_m)
        continue;
      Box3 seen = truth;
      seen.center_m += Eigen::Vector3d(n01(rng), n01(rng), 0.3 * n01(rng)) * s.detection_sigma_m;
      seen.yaw_rad += s.detection_sigma_yaw_rad * n01(rng);
      Detection d;
      d.box_sensor = transformBox(f.T_world_ego_true.inverse(), seen);
      d.confidence = s.detection_confidence;
      d.raw_score = s.detection_confidence;
      f.detections.push_back(d);
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace slammot::test
