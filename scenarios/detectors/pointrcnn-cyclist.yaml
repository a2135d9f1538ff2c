# PointRCNN cyclist detector profile (equal to detectorProfileByName("pointrcnn-cyclist"), checked by tests/detector).
# For DetectorConfig's per-class profiles: a scenario's `detector: {cyclist_profile: pointrcnn-cyclist}`.
# M = measured by scripts/kitti-detector-error-stats on AB3DMOT's PointRCNN KITTI val detections
# (/work/shared/kitti/detections/pointrcnn_val/Cyclist) against label_02 of the 11 val sequences;
# ranges 0-15/15-30/30-45 m. Size sigmas are for a KITTI car's size (the model scales them by size / car size).
# Fields not listed keep the defaults of DetectorProfile (sim/include/sim/detector/detector_profile.hpp).

name: pointrcnn-cyclist
recall_max: 0.97  # M: recall 0.979 unoccluded, 0.959 overall
points_at_half_recall: 12.0  # M: recall 0.93 at 30-45 m (larger than a pedestrian)
occlusion_recall_drop: 0.0  # the points occlusion removes carry the drop (no second one)
center_sigma_across_m: 0.02  # F: the emulated across sigma matches the fidelity rows (all training 0.034 / 0.028 m)
center_sigma_across_per_m: 0.0003
center_sigma_along_m: 0.04  # M: 0.045 / 0.056 / 0.075 m
center_sigma_along_per_m: 0.0009
center_sigma_z_m: 0.05  # M: 0.057 / 0.061 / 0.082 m
center_sigma_z_per_m: 0.0008
length_sigma_m: 0.20  # M: 0.092 m at length 1.78 m (scale 0.46)
length_sigma_per_m: 0.0
width_sigma_m: 0.23  # M: 0.101 m at width 0.71 m (scale 0.43)
height_sigma_m: 0.072  # M: 0.083 m at height 1.76 m (scale 1.15)
yaw_sigma_rad: 0.055  # F: flips folded
yaw_sigma_per_m: 0.0003
yaw_flip_rate: 0.003  # F
center_error_corr: 0.55  # F
score_offset: 0.9  # with gain and noise: TP raw 5/50/95 % 2.1/6.7/9.8 (M)
score_iou_gain: 5.0
score_noise_sigma: 0.7
raw_score_kind: linear
raw_score_scale: 2.0
raw_score_offset: 3.645319  # AB3DMOT get_threshold(): PointRCNN Cyclist
score_floor: -2.246  # M: raw floor -0.847 = 2 s + 3.645
fp_rate_per_frame: 0.289  # M: single-box ghosts in the camera view (all training)
fp_rate_fov_deg: 80.0  # drawn x 360 / 80 per sweep
yaw_error_corr: 0.42  # F
occlusion_sigma_gain: 0.0  # the sigmas are fitted over all cyclists
occlusion_bias_fraction: 0.25  # as the car and pedestrian detectors
fp_max_range_m: 70.0
scope_half_length_m: 70.4  # PointRCNN's point-cloud scope (as the car detector)
scope_half_width_m: 40.0
fp_score_mean_excess: 0.487  # M: single-box ghosts 0.974 raw / scale 2 (all training)
fp_on_clutter_fraction: 0.8
fp_clutter_range_exponent: 2.5  # F: the range quantiles once phantoms live as long as real ghosts
