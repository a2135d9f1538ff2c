#include <cmath>
#include <stdexcept>
#include <string>

#include "slammot/odometry/odometry_config.hpp"

namespace slammot {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("OdometryConfig.") + field + " " + rule);
}

}  // namespace

void validateOdometryConfig(const OdometryConfig& c) {
  require(c.min_range_m >= 0.0 && std::isfinite(c.min_range_m), "min_range_m", "must be >= 0");
  require(c.max_range_m > c.min_range_m && std::isfinite(c.max_range_m), "max_range_m",
          "must exceed min_range_m");
  require(c.voxel_size_m > 0.0 && std::isfinite(c.voxel_size_m), "voxel_size_m", "must be > 0");
  require(c.frame_voxel_ratio > 0.0, "frame_voxel_ratio", "must be > 0");
  require(c.source_voxel_ratio > 0.0, "source_voxel_ratio", "must be > 0");
  require(c.max_points_per_voxel >= 1 && c.max_points_per_voxel <= 255, "max_points_per_voxel",
          "must be in [1, 255]");
  require(c.min_map_point_spacing_m >= 0.0, "min_map_point_spacing_m", "must be >= 0");
  require(c.sweep_period_s > 0.0, "sweep_period_s", "must be > 0");
  require(std::isfinite(c.reference_time_offset_s), "reference_time_offset_s", "must be finite");
  require(c.deskew_refinements >= 0, "deskew_refinements", "must be >= 0");
  require(c.deskew_refine_min_change_m >= 0.0, "deskew_refine_min_change_m", "must be >= 0");
  require(c.dynamic_box_margin_m >= 0.0, "dynamic_box_margin_m", "must be >= 0");
  require(c.dynamic_max_removed_fraction >= 0.0 && c.dynamic_max_removed_fraction <= 1.0,
          "dynamic_max_removed_fraction", "must be in [0, 1]");
  require(c.max_iterations >= 1, "max_iterations", "must be >= 1");
  require(c.convergence_tolerance > 0.0, "convergence_tolerance", "must be > 0");
  require(c.min_correspondences >= 6, "min_correspondences", "must be >= 6");
  require(c.initial_threshold_m > 0.0, "initial_threshold_m", "must be > 0");
  require(c.min_motion_m >= 0.0, "min_motion_m", "must be >= 0");
  require(c.min_threshold_m > 0.0, "min_threshold_m", "must be > 0");
  require(c.kernel_ratio > 0.0 && c.min_kernel_m > 0.0, "kernel_ratio/min_kernel_m", "must be > 0");
  require(c.threshold_ratio > 0.0, "threshold_ratio", "must be > 0");
  require(c.fine_kernel_m >= 0.0, "fine_kernel_m", "must be >= 0 (0 = off)");
  require(c.fine_threshold_m > 0.0, "fine_threshold_m", "must be > 0");
  require(c.keyframe_distance_m > 0.0, "keyframe_distance_m", "must be > 0");
  require(c.keyframe_angle_rad > 0.0, "keyframe_angle_rad", "must be > 0");
  require(c.keyframe_max_interval_s >= 0.0, "keyframe_max_interval_s", "must be >= 0");
  require(c.covariance_floor_translation_m > 0.0, "covariance_floor_translation_m", "must be > 0");
  require(c.covariance_floor_rotation_rad > 0.0, "covariance_floor_rotation_rad", "must be > 0");
  require(c.prediction_sigma_translation_m > 0.0, "prediction_sigma_translation_m", "must be > 0");
  require(c.prediction_sigma_rotation_rad > 0.0, "prediction_sigma_rotation_rad", "must be > 0");
  require(c.calibrated_covariance_scale > 0.0 && std::isfinite(c.calibrated_covariance_scale),
          "calibrated_covariance_scale", "must be finite and > 0");
  require(c.calibrated_rotation_sigma_per_rad >= 0.0 &&
              std::isfinite(c.calibrated_rotation_sigma_per_rad),
          "calibrated_rotation_sigma_per_rad", "must be finite and >= 0");
  require(c.output_map_voxel_m > 0.0, "output_map_voxel_m", "must be > 0");
  require(c.motion_prior_weight >= 0.0 && std::isfinite(c.motion_prior_weight),
          "motion_prior_weight", "must be >= 0");
  require(c.motion_prior_lever_m > 0.0, "motion_prior_lever_m", "must be > 0");
  require(c.plane_sample_stride >= 1, "plane_sample_stride", "must be >= 1");
}

}  // namespace slammot
