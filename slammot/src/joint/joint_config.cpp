#include "slammot/joint/joint_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slammot {
namespace {

void requirePositive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("JointConfig.") + field + " must be finite and > 0");
  }
}

void requireNonNegative(double v, const char* field) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("JointConfig.") + field + " must be finite and >= 0");
  }
}

}  // namespace

void validateJointConfig(const JointConfig& c) {
  if (c.window_keyframes < 2)
    throw std::invalid_argument("JointConfig.window_keyframes must be >= 2");
  requireNonNegative(c.decouple_ego_below_speed_mps, "decouple_ego_below_speed_mps");
  if (c.couple_ego_min_track_hits < 0)
    throw std::invalid_argument("JointConfig.couple_ego_min_track_hits must be >= 0");
  requireNonNegative(c.decouple_ego_above_aspect_change_rad,
                     "decouple_ego_above_aspect_change_rad");
  if (c.decouple_ego_above_aspect_change_rad > M_PI)
    throw std::invalid_argument("JointConfig.decouple_ego_above_aspect_change_rad must be <= pi");
  requirePositive(c.prior_sigma_translation_m, "prior_sigma_translation_m");
  requirePositive(c.prior_sigma_rotation_rad, "prior_sigma_rotation_rad");
  requirePositive(c.min_odometry_sigma_forward_m, "min_odometry_sigma_forward_m");
  requirePositive(c.min_odometry_sigma_lateral_m, "min_odometry_sigma_lateral_m");
  requirePositive(c.min_odometry_sigma_vertical_m, "min_odometry_sigma_vertical_m");
  requirePositive(c.min_odometry_sigma_roll_rad, "min_odometry_sigma_roll_rad");
  requirePositive(c.min_odometry_sigma_pitch_rad, "min_odometry_sigma_pitch_rad");
  requirePositive(c.min_odometry_sigma_yaw_rad, "min_odometry_sigma_yaw_rad");
  requireNonNegative(c.max_odometry_sigma_translation_m, "max_odometry_sigma_translation_m");
  requireNonNegative(c.max_odometry_sigma_rotation_rad, "max_odometry_sigma_rotation_rad");
  // A ceiling under a floor would undo the floor.
  const double max_floor_m =
      std::max({c.min_odometry_sigma_forward_m, c.min_odometry_sigma_lateral_m,
                c.min_odometry_sigma_vertical_m});
  const double max_floor_rad =
      std::max({c.min_odometry_sigma_roll_rad, c.min_odometry_sigma_pitch_rad,
                c.min_odometry_sigma_yaw_rad});
  if (c.max_odometry_sigma_translation_m > 0.0 && c.max_odometry_sigma_translation_m < max_floor_m)
    throw std::invalid_argument(
        "JointConfig.max_odometry_sigma_translation_m must be 0 or >= every "
        "min_odometry_sigma_*_m");
  if (c.max_odometry_sigma_rotation_rad > 0.0 && c.max_odometry_sigma_rotation_rad < max_floor_rad)
    throw std::invalid_argument(
        "JointConfig.max_odometry_sigma_rotation_rad must be 0 or >= every "
        "min_odometry_sigma_*_rad");
  requirePositive(c.fallback_odometry_sigma_translation_m, "fallback_odometry_sigma_translation_m");
  requirePositive(c.fallback_odometry_sigma_rotation_rad, "fallback_odometry_sigma_rotation_rad");
  if (c.solver_max_iterations < 1)
    throw std::invalid_argument("JointConfig.solver_max_iterations must be >= 1");
  requirePositive(c.max_ego_correction_m, "max_ego_correction_m");
  requirePositive(c.max_ego_correction_rad, "max_ego_correction_rad");
  if (!(c.max_cost_increase_ratio >= 1.0)) {
    throw std::invalid_argument("JointConfig.max_cost_increase_ratio must be >= 1");
  }
  if (c.covariance_every_n_keyframes < 0) {
    throw std::invalid_argument("JointConfig.covariance_every_n_keyframes must be >= 0");
  }
  requireNonNegative(c.covariance_scan_scale, "covariance_scan_scale");
  requireNonNegative(c.covariance_drift_horizontal_m, "covariance_drift_horizontal_m");
  requireNonNegative(c.covariance_drift_vertical_m, "covariance_drift_vertical_m");
  requireNonNegative(c.covariance_drift_tilt_rad, "covariance_drift_tilt_rad");
  requireNonNegative(c.covariance_drift_yaw_rad, "covariance_drift_yaw_rad");
  requireNonNegative(c.covariance_turn_translation_m, "covariance_turn_translation_m");
  requireNonNegative(c.covariance_turn_yaw_rad, "covariance_turn_yaw_rad");
  requirePositive(c.covariance_object_noise_scale, "covariance_object_noise_scale");
  if (c.batch_max_iterations < 1)
    throw std::invalid_argument("JointConfig.batch_max_iterations must be >= 1");
}

}  // namespace slammot
