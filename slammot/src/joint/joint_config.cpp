#include "slammot/joint/joint_config.hpp"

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

}  // namespace

void validateJointConfig(const JointConfig& c) {
  if (c.window_keyframes < 2)
    throw std::invalid_argument("JointConfig.window_keyframes must be >= 2");
  if (!(c.decouple_ego_below_speed_mps >= 0.0) || !std::isfinite(c.decouple_ego_below_speed_mps)) {
    throw std::invalid_argument("JointConfig.decouple_ego_below_speed_mps must be finite and >= 0");
  }
  if (c.couple_ego_min_track_hits < 0)
    throw std::invalid_argument("JointConfig.couple_ego_min_track_hits must be >= 0");
  requirePositive(c.prior_sigma_translation_m, "prior_sigma_translation_m");
  requirePositive(c.prior_sigma_rotation_rad, "prior_sigma_rotation_rad");
  requirePositive(c.min_odometry_sigma_forward_m, "min_odometry_sigma_forward_m");
  requirePositive(c.min_odometry_sigma_lateral_m, "min_odometry_sigma_lateral_m");
  requirePositive(c.min_odometry_sigma_vertical_m, "min_odometry_sigma_vertical_m");
  requirePositive(c.min_odometry_sigma_roll_rad, "min_odometry_sigma_roll_rad");
  requirePositive(c.min_odometry_sigma_pitch_rad, "min_odometry_sigma_pitch_rad");
  requirePositive(c.min_odometry_sigma_yaw_rad, "min_odometry_sigma_yaw_rad");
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
  if (c.batch_max_iterations < 1)
    throw std::invalid_argument("JointConfig.batch_max_iterations must be >= 1");
}

}  // namespace slammot
