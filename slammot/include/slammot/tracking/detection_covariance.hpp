#pragma once
// Detection uncertainty (Sec. III-D): Sigma_j = Gamma (1 - c_det,j) beta, with Gamma the detector's
// base covariance of (x, y, z, yaw) in the sensor frame, its xy part aligned with the sensor ray.

#include <Eigen/Core>

#include "slammot/tracking/tracker_config.hpp"

namespace slammot {

/// Gamma for a detection centred at `center_sensor_m`: sigma_along along the ray (xy), sigma_across
/// across it, z and yaw independent. At the sensor origin the ray is taken as +x.
Eigen::Matrix4d detectorBaseCovariance(const DetectionNoiseConfig& noise,
                                       const Eigen::Vector3d& center_sensor_m);

/// Scale (1 - c_det) beta clamped to [min_covariance_scale, max_covariance_scale]; 1 when the
/// method does not use detection confidence (Sigma_j = Gamma).
double detectionCovarianceScale(const ConfidenceConfig& config, double c_det);

/// Sigma_j in the sensor frame, Gamma from the class model of `cls`.
Eigen::Matrix4d detectionCovariance(const TrackerConfig& config, ObjectClass cls,
                                    const Eigen::Vector3d& center_sensor_m, double c_det);

}  // namespace slammot
