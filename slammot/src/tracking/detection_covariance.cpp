#include "slammot/tracking/detection_covariance.hpp"

#include <algorithm>
#include <cmath>

namespace slammot {

Eigen::Matrix4d detectorBaseCovariance(const DetectionNoiseConfig& noise,
                                       const Eigen::Vector3d& center_sensor_m) {
  Eigen::Vector2d ray = center_sensor_m.head<2>();
  const double range = ray.norm();
  ray = range > 1e-6 ? Eigen::Vector2d(ray / range) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-ray.y(), ray.x());
  Eigen::Matrix4d gamma = Eigen::Matrix4d::Zero();
  gamma.topLeftCorner<2, 2>() =
      noise.sigma_along_ray_m * noise.sigma_along_ray_m * ray * ray.transpose() +
      noise.sigma_across_ray_m * noise.sigma_across_ray_m * across * across.transpose();
  gamma(2, 2) = noise.sigma_z_m * noise.sigma_z_m;
  gamma(3, 3) = noise.sigma_yaw_rad * noise.sigma_yaw_rad;
  return gamma;
}

double detectionCovarianceScale(const ConfidenceConfig& config, double c_det) {
  if (!config.use_detection_covariance) return 1.0;  // Sigma_j = Gamma
  const double scale = (1.0 - std::clamp(c_det, 0.0, 1.0)) * config.beta;
  return std::clamp(scale, config.min_covariance_scale, config.max_covariance_scale);
}

Eigen::Matrix4d detectionCovariance(const TrackerConfig& config, ObjectClass cls,
                                    const Eigen::Vector3d& center_sensor_m, double c_det) {
  return detectorBaseCovariance(config.model(cls).detection_noise, center_sensor_m) *
         detectionCovarianceScale(config.confidence, c_det);
}

}  // namespace slammot
