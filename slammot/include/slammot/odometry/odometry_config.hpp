#pragma once
// Configuration of the LiDAR odometry (docs/method.md, paper Sec. III-B): KISS-ICP-like scan-to-map
// ICP (point-to-plane where the map is planar) on a voxel-hash local map, with deskew,
// dynamic-point removal and keyframes.

namespace slammot {

struct OdometryConfig {
  // --- input filtering ---
  double min_range_m = 2.0;    ///< Points closer than this (ego body, noise) are dropped.
  double max_range_m = 100.0;  ///< Points farther than this are dropped; also the local map radius.

  // --- voxel sizes (KISS-ICP: map voxel = max_range / 100) ---
  double voxel_size_m = 1.0;        ///< Local-map voxel edge.
  double frame_voxel_ratio = 0.5;   ///< Scan downsampled at ratio * voxel_size_m (map input).
  double source_voxel_ratio = 1.5;  ///< ... and again at ratio * voxel_size_m (ICP source).
  int max_points_per_voxel = 20;    ///< Local-map capacity per voxel (<= 255).
  /// A map point closer than this to one already in its voxel is not added (0 = add all).
  double min_map_point_spacing_m = 0.1;

  // --- motion compensation ---
  bool deskew = true;           ///< Deskew with the constant-velocity motion (needs time_offset_s).
  double sweep_period_s = 0.1;  ///< Time between sweeps, used when stamps give no usable dt.
  /// Time offset within the sweep (from its start, as PointCloud::time_offset_s) at which the
  /// deskewed cloud and the output pose are expressed. 0 = sweep start = Frame::stamp_s.
  double reference_time_offset_s = 0.0;
  /// Extra passes that re-deskew with the velocity just estimated and re-register (0 = KISS-ICP).
  int deskew_refinements = 1;
  /// A refinement pass runs only when the new velocity moves points by at least this much over a
  /// sweep (translation change * period + rotation change * 30 m * period).
  double deskew_refine_min_change_m = 0.01;

  // --- dynamic-point removal (paper's X vs X* rows) ---
  bool remove_dynamic = true;         ///< Leave points inside the given boxes out of ICP and maps.
  double dynamic_box_margin_m = 0.3;  ///< Boxes inflated by this on every side.
  /// A box set that would leave out more than this fraction of a scan's valid points is not
  /// believed (false detections around the sensor can cover the near ground) and the scan is
  /// registered with all its points: ICP's robust kernel copes with the dynamic ones, while a
  /// starved scan falls back to the prediction (1: never skip).
  double dynamic_max_removed_fraction = 0.5;

  // --- registration (Gauss-Newton, Geman-McClure IRLS) ---
  /// Point-to-plane against planar map voxels (point-to-point elsewhere); false = KISS-ICP's
  /// point-to-point everywhere.
  bool point_to_plane = true;
  /// Every n-th static point of a scan feeds the voxel planes (1 = all; the map samples are the
  /// downsampled scan regardless).
  int plane_sample_stride = 2;
  int max_iterations = 100;
  double convergence_tolerance = 1e-4;  ///< Stop when the update's norm (m, rad) falls below.
  int min_correspondences = 30;         ///< Fewer -> registration rejected, pose = prediction.
  double initial_threshold_m = 2.0;     ///< Adaptive threshold sigma before any motion sample.
  double min_motion_m = 0.1;            ///< Frames moving less do not update the threshold model.
  double min_threshold_m = 0.5;  ///< Floor on the adaptive sigma: after a long stop the model
                                 ///< shrinks, and a turn's onset would escape 3 sigma.
  /// Geman-McClure scale kappa = kernel_ratio * sigma (sigma: adaptive threshold), floored.
  double kernel_ratio = 1.0;
  double min_kernel_m = 0.1;
  /// Correspondences within threshold_ratio * sigma are used (KISS-ICP: 3 sigma).
  double threshold_ratio = 3.0;
  /// Refinement stage after convergence (when narrower): kernel and correspondence distance.
  double fine_kernel_m = 0.1;
  double fine_threshold_m = 0.5;
  /// Constant-velocity prior in ICP, as a fraction of the correspondence count (0 = off): keeps
  /// a direction that the scene barely constrains (a corridor along its axis) on the prediction.
  /// Not applied before the velocity is known (the first two scans).
  double motion_prior_weight = 0.01;
  double motion_prior_lever_m = 10.0;  ///< Lever arm scaling the rotation prior (m).

  // --- keyframes and the odometry factor's covariance ---
  double keyframe_distance_m = 1.0;    ///< New keyframe after this travel since the last one ...
  double keyframe_angle_rad = 0.1745;  ///< ... or this rotation (10 deg) ...
  double keyframe_max_interval_s =
      2.0;  ///< ... or this time (0 = off), so standing still is anchored.
  /// Per-frame covariance = ICP Hessian inverse * residual variance + diag(floor^2). The floors
  /// are the odometry's measured error per scan; looser ones let the joint graph's object factors
  /// push the ego around (figures: eval/BENCHMARKS.md, "Figures moved from core comments").
  double covariance_floor_translation_m = 0.001;
  double covariance_floor_rotation_rad = 0.00005;
  /// Per-frame sigmas used when a frame fell back to the prediction.
  double prediction_sigma_translation_m = 0.5;
  double prediction_sigma_rotation_rad = 0.05;
  /// The calibrated per-frame covariance (OdometryResult::calibrated_*; part of the reported ego
  /// covariance's drift, ego_covariance_model.hpp, not the joint graph's weights): scale * s^2
  /// H^-1 of the ICP plus (rotation_sigma_per_rad * |rotation of the scan step|)^2 on each
  /// rotation axis, no floors. The scale is far below 1: a scan registers against the map, so
  /// only a small share of its error stays in the map's error (eval/BENCHMARKS.md, "Ego NEES,
  /// session 12", where both were fitted with the model's other terms).
  double calibrated_covariance_scale = 3.2e-4;
  double calibrated_rotation_sigma_per_rad = 1.4e-4;

  // --- accumulated static map output ---
  bool build_output_map = true;      ///< Keep every keyframe's static points for mapPoints().
  double output_map_voxel_m = 0.25;  ///< One point per voxel of this edge in the output map.
};

/// Throws std::invalid_argument naming the first unusable field.
void validateOdometryConfig(const OdometryConfig& config);

}  // namespace slammot
