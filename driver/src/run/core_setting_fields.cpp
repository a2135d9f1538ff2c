#include "core_setting_fields.hpp"

namespace slammot::driver::core_fields {

#define SLAMMOT_FIELD(S, f) \
  Field<S> { #f, &S::f }

const Table<DetectionNoiseConfig>& detectionNoiseFields() {
  using S = DetectionNoiseConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, sigma_along_ray_m), SLAMMOT_FIELD(S, sigma_across_ray_m),
                          SLAMMOT_FIELD(S, sigma_z_m), SLAMMOT_FIELD(S, sigma_yaw_rad)};
  return t;
}

const Table<CtrvNoiseConfig>& processNoiseFields() {
  using S = CtrvNoiseConfig;
  static const Table<S> t{
      SLAMMOT_FIELD(S, sigma_xy_m_per_sqrt_s), SLAMMOT_FIELD(S, sigma_z_m_per_sqrt_s),
      SLAMMOT_FIELD(S, sigma_yaw_rad_per_sqrt_s), SLAMMOT_FIELD(S, sigma_v_mps_per_sqrt_s),
      SLAMMOT_FIELD(S, sigma_omega_radps_per_sqrt_s)};
  return t;
}

const Table<Ab3dmotConfig>& ab3dmotFields() {
  using S = Ab3dmotConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, min_hits),
                          SLAMMOT_FIELD(S, max_age_frames),
                          SLAMMOT_FIELD(S, iou_threshold),
                          SLAMMOT_FIELD(S, init_pos_variance),
                          SLAMMOT_FIELD(S, init_vel_variance),
                          SLAMMOT_FIELD(S, process_pos_variance),
                          SLAMMOT_FIELD(S, process_vel_variance),
                          SLAMMOT_FIELD(S, measurement_variance)};
  return t;
}

// A class model's own fields (its detection_noise and process_noise have their tables).
const Table<ClassModel>& classModelFields() {
  using S = ClassModel;
  static const Table<S> t{SLAMMOT_FIELD(S, prediction_gate_max_sigma_m),
                          SLAMMOT_FIELD(S, prediction_gate_accel_along_mps2),
                          SLAMMOT_FIELD(S, prediction_gate_accel_across_mps2),
                          SLAMMOT_FIELD(S, birth_min_confidence),
                          SLAMMOT_FIELD(S, confirm_hits),
                          SLAMMOT_FIELD(S, report_min_mean_confidence),
                          SLAMMOT_FIELD(S, tentative_max_missed_frames),
                          SLAMMOT_FIELD(S, max_missed_frames),
                          SLAMMOT_FIELD(S, max_reported_misses),
                          SLAMMOT_FIELD(S, birth_max_speed_mps),
                          SLAMMOT_FIELD(S, duplicate_min_bev_iou),
                          SLAMMOT_FIELD(S, constant_velocity_motion)};
  return t;
}

// TrackerConfig's own fields, one table per group; their YAML names stay flat (`tracker.beta`).
const Table<ConfidenceConfig>& confidenceFields() {
  using S = ConfidenceConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, alpha),
                          SLAMMOT_FIELD(S, beta),
                          SLAMMOT_FIELD(S, min_covariance_scale),
                          SLAMMOT_FIELD(S, max_covariance_scale),
                          SLAMMOT_FIELD(S, use_prediction_confidence),
                          SLAMMOT_FIELD(S, use_detection_covariance),
                          SLAMMOT_FIELD(S, weight_by_detection_confidence)};
  return t;
}

const Table<GateConfig>& gateFields() {
  using S = GateConfig;
  static const Table<S> t{
      SLAMMOT_FIELD(S, gate_sigma), SLAMMOT_FIELD(S, gate_with_prediction_covariance),
      SLAMMOT_FIELD(S, prediction_gate_chi2), SLAMMOT_FIELD(S, prediction_gate_min_c_pre),
      SLAMMOT_FIELD(S, revival_min_confidence)};
  return t;
}

const Table<LifecycleConfig>& lifecycleFields() {
  using S = LifecycleConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, min_detection_confidence),
                          SLAMMOT_FIELD(S, reacquire_min_misses),
                          SLAMMOT_FIELD(S, reacquire_max_accel_mps2),
                          SLAMMOT_FIELD(S, size_smoothing),
                          SLAMMOT_FIELD(S, score_drop_per_miss),
                          SLAMMOT_FIELD(S, output_lag_frames),
                          SLAMMOT_FIELD(S, class_aware),
                          SLAMMOT_FIELD(S, correct_yaw_flips)};
  return t;
}

const Table<WindowConfig>& windowFields() {
  using S = WindowConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, window_frames), SLAMMOT_FIELD(S, solver_max_iterations),
                          SLAMMOT_FIELD(S, max_association_rounds),
                          SLAMMOT_FIELD(S, flood_warning_detections)};
  return t;
}

// Named with their `unknown_ego_` prefix, as in the YAML.
const Table<UnknownEgoConfig>& unknownEgoFields() {
  using S = UnknownEgoConfig;
  static const Table<S> t{
      Field<S>{"unknown_ego_sigma_xy_m_per_sqrt_s", &S::sigma_xy_m_per_sqrt_s},
      Field<S>{"unknown_ego_gate_max_sigma_m", &S::gate_max_sigma_m},
      Field<S>{"unknown_ego_gate_accel_across_mps2", &S::gate_accel_across_mps2},
      Field<S>{"unknown_ego_constant_velocity_motion", &S::constant_velocity_motion}};
  return t;
}

// Every field but remove_dynamic (SlamMotConfig.remove_dynamic_points, --keep-dynamic-points).
const Table<OdometryConfig>& odometryFields() {
  using S = OdometryConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, min_range_m),
                          SLAMMOT_FIELD(S, max_range_m),
                          SLAMMOT_FIELD(S, voxel_size_m),
                          SLAMMOT_FIELD(S, frame_voxel_ratio),
                          SLAMMOT_FIELD(S, source_voxel_ratio),
                          SLAMMOT_FIELD(S, max_points_per_voxel),
                          SLAMMOT_FIELD(S, min_map_point_spacing_m),
                          SLAMMOT_FIELD(S, deskew),
                          SLAMMOT_FIELD(S, sweep_period_s),
                          SLAMMOT_FIELD(S, reference_time_offset_s),
                          SLAMMOT_FIELD(S, deskew_refinements),
                          SLAMMOT_FIELD(S, deskew_refine_min_change_m),
                          SLAMMOT_FIELD(S, dynamic_box_margin_m),
                          SLAMMOT_FIELD(S, dynamic_max_removed_fraction),
                          SLAMMOT_FIELD(S, point_to_plane),
                          SLAMMOT_FIELD(S, plane_sample_stride),
                          SLAMMOT_FIELD(S, max_iterations),
                          SLAMMOT_FIELD(S, convergence_tolerance),
                          SLAMMOT_FIELD(S, min_correspondences),
                          SLAMMOT_FIELD(S, initial_threshold_m),
                          SLAMMOT_FIELD(S, min_motion_m),
                          SLAMMOT_FIELD(S, min_threshold_m),
                          SLAMMOT_FIELD(S, kernel_ratio),
                          SLAMMOT_FIELD(S, min_kernel_m),
                          SLAMMOT_FIELD(S, threshold_ratio),
                          SLAMMOT_FIELD(S, fine_kernel_m),
                          SLAMMOT_FIELD(S, fine_threshold_m),
                          SLAMMOT_FIELD(S, motion_prior_weight),
                          SLAMMOT_FIELD(S, motion_prior_lever_m),
                          SLAMMOT_FIELD(S, keyframe_distance_m),
                          SLAMMOT_FIELD(S, keyframe_angle_rad),
                          SLAMMOT_FIELD(S, keyframe_max_interval_s),
                          SLAMMOT_FIELD(S, covariance_floor_translation_m),
                          SLAMMOT_FIELD(S, covariance_floor_rotation_rad),
                          SLAMMOT_FIELD(S, prediction_sigma_translation_m),
                          SLAMMOT_FIELD(S, prediction_sigma_rotation_rad),
                          SLAMMOT_FIELD(S, calibrated_covariance_scale),
                          SLAMMOT_FIELD(S, calibrated_rotation_sigma_per_rad),
                          SLAMMOT_FIELD(S, build_output_map),
                          SLAMMOT_FIELD(S, output_map_voxel_m)};
  return t;
}

const Table<JointConfig>& jointFields() {
  using S = JointConfig;
  static const Table<S> t{SLAMMOT_FIELD(S, window_keyframes),
                          SLAMMOT_FIELD(S, marginalize_ego_keyframes),
                          SLAMMOT_FIELD(S, decouple_ego_below_speed_mps),
                          SLAMMOT_FIELD(S, couple_ego_min_track_hits),
                          SLAMMOT_FIELD(S, decouple_ego_above_aspect_change_rad),
                          SLAMMOT_FIELD(S, prior_sigma_translation_m),
                          SLAMMOT_FIELD(S, prior_sigma_rotation_rad),
                          SLAMMOT_FIELD(S, min_odometry_sigma_yaw_rad),
                          SLAMMOT_FIELD(S, min_odometry_sigma_forward_m),
                          SLAMMOT_FIELD(S, min_odometry_sigma_lateral_m),
                          SLAMMOT_FIELD(S, min_odometry_sigma_vertical_m),
                          SLAMMOT_FIELD(S, min_odometry_sigma_roll_rad),
                          SLAMMOT_FIELD(S, min_odometry_sigma_pitch_rad),
                          SLAMMOT_FIELD(S, max_odometry_sigma_translation_m),
                          SLAMMOT_FIELD(S, max_odometry_sigma_rotation_rad),
                          SLAMMOT_FIELD(S, fallback_odometry_sigma_translation_m),
                          SLAMMOT_FIELD(S, fallback_odometry_sigma_rotation_rad),
                          SLAMMOT_FIELD(S, solver_max_iterations),
                          SLAMMOT_FIELD(S, max_ego_correction_m),
                          SLAMMOT_FIELD(S, max_ego_correction_rad),
                          SLAMMOT_FIELD(S, max_cost_increase_ratio),
                          SLAMMOT_FIELD(S, covariance_every_n_keyframes),
                          SLAMMOT_FIELD(S, propagate_anchor_covariance),
                          SLAMMOT_FIELD(S, covariance_scan_scale),
                          SLAMMOT_FIELD(S, covariance_drift_horizontal_m),
                          SLAMMOT_FIELD(S, covariance_drift_vertical_m),
                          SLAMMOT_FIELD(S, covariance_drift_tilt_rad),
                          SLAMMOT_FIELD(S, covariance_drift_yaw_rad),
                          SLAMMOT_FIELD(S, covariance_turn_translation_m),
                          SLAMMOT_FIELD(S, covariance_turn_yaw_rad),
                          SLAMMOT_FIELD(S, covariance_object_noise_scale),
                          SLAMMOT_FIELD(S, keep_history_for_batch),
                          SLAMMOT_FIELD(S, batch_max_iterations)};
  return t;
}

#undef SLAMMOT_FIELD

}  // namespace slammot::driver::core_fields
