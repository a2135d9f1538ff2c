# PointRCNN pedestrian detector profile (equal to detectorProfileByName("pointrcnn-pedestrian"), checked by tests/detector).
# For DetectorConfig's per-class profiles: a scenario's `detector: {pedestrian_profile: pointrcnn-pedestrian}`.
# M = measured by scripts/kitti-detector-error-stats on AB3DMOT's PointRCNN KITTI val detections
# (/work/shared/kitti/detections/pointrcnn_val/Pedestrian) against label_02 of the 11 val sequences;
# ranges 0-15/15-30/30-45 m. Size sigmas are for a KITTI car's size (the model scales them by size / car size).
# Fields not listed keep the defaults of DetectorProfile (sim/include/sim/detector/detector_profile.hpp).

name: pointrcnn-pedestrian
recall_max: 0.90  # M: recall 0.875 at 0-15 m, 0.883 unoccluded
points_at_half_recall: 35.0  # M: recall 0.72 / 0.40 at 15-30 / 30-45 m (few points)
occlusion_recall_drop: 0.0  # the points occlusion removes carry the drop (no second one)
center_sigma_across_m: 0.045  # F: fitted to `slammot fidelity` rows, PointRCNN train-minus-val (no clear range trend)
center_sigma_across_per_m: 0.0003
center_sigma_along_m: 0.05  # M: 0.056 / 0.064 / 0.076 m
center_sigma_along_per_m: 0.0007
center_sigma_z_m: 0.05  # M: 0.056 / 0.061 / 0.097 m
center_sigma_z_per_m: 0.001
length_sigma_m: 0.60  # M: 0.144 m at length 0.93 m (scale 0.24)
length_sigma_per_m: 0.0
width_sigma_m: 0.27  # M: 0.124 m at width 0.76 m (scale 0.46)
height_sigma_m: 0.076  # M: 0.087 m at height 1.76 m (scale 1.15)
yaw_sigma_rad: 0.13  # F: flips folded
yaw_sigma_per_m: 0.0
yaw_flip_rate: 0.05  # F
center_error_corr: 0.6  # F: between the along- and across-ray lag-1
score_offset: 0.5  # F with gain and noise: TP raw score quantiles, Spearman(score, IoU)
score_iou_gain: 2.0  # F
score_noise_sigma: 0.65  # F
raw_score_kind: linear
raw_score_scale: 2.0  # the car detector's scale
raw_score_offset: 2.683133  # AB3DMOT get_threshold(): PointRCNN Pedestrian
score_floor: -1.765  # M: raw floor -0.847 = 2 s + 2.683
fp_rate_per_frame: 0.496  # M: single-box ghosts in the camera view (all training)
fp_rate_fov_deg: 80.0  # drawn x 360 / 80 per sweep
yaw_error_corr: 0.53  # F
occlusion_bias_fraction: 0.25  # as the car detector
occlusion_sigma_gain: 0.0  # the sigmas are fitted over all pedestrians
scope_half_length_m: 70.4  # PointRCNN's point-cloud scope (as the car detector)
scope_half_width_m: 40.0
fp_score_mean_excess: 0.4385  # M: single-box ghosts 0.877 raw / scale 2 (all training)
fp_on_clutter_fraction: 0.8
fp_clutter_range_exponent: 1.0  # clutter picked with weight r^1: its false positives lie nearer than the car detector's (docs/detector-false-positives.md)
