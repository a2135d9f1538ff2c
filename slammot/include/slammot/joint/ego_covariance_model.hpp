#pragma once
// The reported ego covariance's model (JointConfig::covariance_*), map-referenced rather than a
// chain of scan steps. The odometry registers every scan against a local map, so a keyframe's
// error is the map's error where the ego is plus the scan's own error against that map:
//   P_k = D_k + K_k,
//   D_k = Ad D_{k-1} Ad^T + Q_k   (the map's error, carried: Ad moves it over the step, so a yaw
//                                  error of the map becomes lateral error as the ego drives on)
//   Q_k = diag(drift^2 * distance) + the odometry's calibrated step covariance
//   K_k = covariance_scan_scale * s_k^2 H_k^-1 + turn^2 * |rotation of the step|  (not carried)
// in the keyframe's ego frame (right perturbation, [rho; phi]). K stays with its keyframe: a scan
// that registers badly (few inliers) or a turn (deskew, latency) widens that keyframe only, while
// the next one, placed against the same map, does not inherit it. The joint graph reports the
// sandwich covariance of its own solve with Q as the odometry factors' noise, plus the same K.

#include <optional>

#include <Eigen/Geometry>

#include "slammot/joint/joint_config.hpp"
#include "slammot/odometry/odometry_result.hpp"

namespace slammot {

/// Q_k of a keyframe step T_prevkf_kf with the odometry's calibrated covariance of that step
/// (the later keyframe's frame; a non-finite one counts as zero).
Matrix6d driftIncrement(const JointConfig& config, const Eigen::Isometry3d& T_prevkf_kf,
                        const Matrix6d& calibrated_step_covariance);

/// C_prev carried over T_step (right perturbations) plus C_step, symmetrised.
Matrix6d composeCovariance(const Matrix6d& prev, const Eigen::Isometry3d& T_step,
                           const Matrix6d& step);

/// A right-perturbation covariance of T_world_ego in the ego block's tangent (ego_covariance.hpp:
/// world-frame translation, then the quaternion delta, half the world-frame rotation vector).
Matrix6d egoToBlockTangent(const Matrix6d& covariance_ego, const Eigen::Isometry3d& T_world_ego);

/// K_k of a keyframe at T_world_ego, reached by T_prevkf_kf, in the block tangent.
Matrix6d keyframeCovarianceTerm(const JointConfig& config, const Matrix6d& registration_covariance,
                                const Eigen::Isometry3d& T_prevkf_kf,
                                const Eigen::Isometry3d& T_world_ego);

/// The model on odometry alone (`separate`).
class MapReferencedCovariance {
 public:
  explicit MapReferencedCovariance(const JointConfig& config) : config_(config) {}
  /// Feeds one frame's odometry; on a keyframe that is due (covarianceDue on the count of
  /// keyframes so far, the first 0), P_k in the block tangent.
  std::optional<Matrix6d> add(const OdometryResult& odometry);

 private:
  JointConfig config_;
  Matrix6d drift_ = Matrix6d::Zero();
  std::optional<Eigen::Isometry3d> T_world_kf_;
  int last_keyframe_index_ = -1;
  int keyframes_ = 0;
};

}  // namespace slammot
