// PointRCNN's Pedestrian and Cyclist detectors (issue 20 item 2), for DetectorConfig's per-class
// profiles. M = measured by `scripts/kitti-detector-error-stats` on AB3DMOT's PointRCNN KITTI val
// detections (pointrcnn_val/{Pedestrian,Cyclist}) against label_02 of the 11 val sequences
// (eval/BENCHMARKS.md, "Pedestrian and cyclist detector profiles"); bins 0-15/15-30/30-45 m.
// Size sigmas are written for a KITTI car's size (the model scales them by size / car size), so
// the measured sigma is divided by the KITTI class mean size over the car reference.

#include "class_profiles.hpp"

namespace slammot::sim::detail {

DetectorProfile pointrcnnPedestrianProfile() {
  DetectorProfile p;
  p.name = "pointrcnn-pedestrian";
  p.recall_max = 0.90;             // M: recall 0.875 at 0-15 m, 0.883 unoccluded
  p.points_at_half_recall = 35.0;  // M: recall 0.72 / 0.40 at 15-30 / 30-45 m (few points)
  p.scope_half_length_m = 70.4;    // PointRCNN's point-cloud scope (as the car detector)
  p.scope_half_width_m = 40.0;
  p.occlusion_recall_drop = 0.0;    // the points occlusion removes carry the drop (no second one)
  p.center_sigma_across_m = 0.045;  // F: no clear range trend in the three bins
  p.center_sigma_across_per_m = 0.0003;
  p.center_sigma_along_m = 0.05;  // M: 0.056 / 0.064 / 0.076 m
  p.center_sigma_along_per_m = 0.0007;
  p.center_sigma_z_m = 0.05;  // M: 0.056 / 0.061 / 0.097 m
  p.center_sigma_z_per_m = 0.001;
  p.length_sigma_m = 0.60;  // M: 0.144 m at length 0.93 m (scale 0.24)
  p.length_sigma_per_m = 0.0;
  p.width_sigma_m = 0.27;    // M: 0.124 m at width 0.76 m (scale 0.46)
  p.height_sigma_m = 0.076;  // M: 0.087 m at height 1.76 m (scale 1.15)
  p.yaw_sigma_rad = 0.13;    // F: flips folded (a person's heading is ill-defined)
  p.yaw_sigma_per_m = 0.0;
  p.yaw_flip_rate = 0.05;        // F
  p.occlusion_sigma_gain = 0.0;  // the sigmas are fitted over all pedestrians, occluded ones too
  p.occlusion_bias_fraction = 0.25;  // as the car detector
  p.center_error_corr = 0.6;         // F: between the along- and across-ray lag-1
  p.yaw_error_corr = 0.53;           // F
  p.score_offset = 0.5;  // F, with gain and noise: TP raw score quantiles, Spearman(score, IoU)
  p.score_iou_gain = 2.0;
  p.score_noise_sigma = 0.65;
  p.raw_score_kind = RawScoreKind::kLinear;
  p.raw_score_scale = 2.0;        // the car detector's scale
  p.raw_score_offset = 2.683133;  // AB3DMOT get_threshold(): PointRCNN Pedestrian
  p.score_floor = -1.765;         // M: raw floor -0.847 = 2 s + 2.683
  p.fp_rate_per_frame =
      0.496;  // M: single-box ghosts per frame in the camera's view (all training)
  p.fp_rate_fov_deg = 80.0;
  p.fp_score_mean_excess = 0.4385;  // M: single-box ghosts 0.877 raw / scale 2 (all training)
  p.fp_on_clutter_fraction = 0.8;
  // F: PointRCNN's pedestrian false positives lie nearer than its car ones (median 27 m on all of
  // training against 45 m): the exponent of 0, 1, 1.5, 2 closest to its range quantiles.
  p.fp_clutter_range_exponent = 1.0;
  return p;
}

DetectorProfile pointrcnnCyclistProfile() {
  DetectorProfile p;
  p.name = "pointrcnn-cyclist";
  p.recall_max = 0.97;             // M: recall 0.979 unoccluded, 0.959 overall
  p.points_at_half_recall = 12.0;  // M: recall 0.93 at 30-45 m (larger than a pedestrian)
  p.scope_half_length_m = 70.4;    // PointRCNN's point-cloud scope (as the car detector)
  p.scope_half_width_m = 40.0;
  p.fp_max_range_m = 70.0;
  p.occlusion_recall_drop = 0.0;  // the points occlusion removes carry the drop (no second one)
  // F: the emulated across-ray sigma (fidelity rows, all training: 0.034 / 0.028 m at 0-15 / 15-30
  // m) comes out above the configured one (occlusion pull, the body's extent), so 0.02 here
  p.center_sigma_across_m = 0.02;
  p.center_sigma_across_per_m = 0.0003;
  p.center_sigma_along_m = 0.04;  // M: 0.045 / 0.056 / 0.075 m
  p.center_sigma_along_per_m = 0.0009;
  p.center_sigma_z_m = 0.05;  // M: 0.057 / 0.061 / 0.082 m
  p.center_sigma_z_per_m = 0.0008;
  p.length_sigma_m = 0.20;  // M: 0.092 m at length 1.78 m (scale 0.46)
  p.length_sigma_per_m = 0.0;
  p.width_sigma_m = 0.23;    // M: 0.101 m at width 0.71 m (scale 0.43)
  p.height_sigma_m = 0.072;  // M: 0.083 m at height 1.76 m (scale 1.15)
  p.yaw_sigma_rad = 0.055;   // F: flips folded
  p.yaw_sigma_per_m = 0.0003;
  p.yaw_flip_rate = 0.003;           // F
  p.occlusion_sigma_gain = 0.0;      // the sigmas are fitted over all cyclists, occluded ones too
  p.occlusion_bias_fraction = 0.25;  // as the car and pedestrian detectors
  p.center_error_corr = 0.55;        // F: between the along- (0.65) and across-ray lag-1
  p.yaw_error_corr = 0.42;           // F
  p.score_offset = 0.9;              // with gain and noise: TP raw 5/50/95 % 2.1/6.7/9.8 (M)
  p.score_iou_gain = 5.0;
  p.score_noise_sigma = 0.7;
  p.raw_score_kind = RawScoreKind::kLinear;
  p.raw_score_scale = 2.0;
  p.raw_score_offset = 3.645319;  // AB3DMOT get_threshold(): PointRCNN Cyclist
  p.score_floor = -2.246;         // M: raw floor -0.847 = 2 s + 3.645
  p.fp_rate_per_frame =
      0.289;  // M: single-box ghosts per frame in the camera's view (all training)
  p.fp_rate_fov_deg = 80.0;
  p.fp_score_mean_excess = 0.487;  // M: single-box ghosts 0.974 raw / scale 2 (all training)
  p.fp_on_clutter_fraction = 0.8;
  // F: the cyclist false positives' range quantiles (val p50 42.8 m) once phantoms live as long
  // as real ghosts (2: p50 36.2 m, outside the tolerance)
  p.fp_clutter_range_exponent = 2.5;
  return p;
}

}  // namespace slammot::sim::detail
