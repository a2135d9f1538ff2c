# PointRCNN pedestrian detector profile (equal to detectorProfileByName("pointrcnn-pedestrian"), checked by tests/detector).
# For DetectorConfig's per-class profiles: a scenario's `detector: {pedestrian_profile: pointrcnn-pedestrian}`.
# M = measured by scripts/kitti-detector-error-stats on AB3DMOT's PointRCNN KITTI val detections
# (/work/shared/kitti/detections/pointrcnn_val/Pedestrian) against label_02 of the 11 val sequences;
# ranges 0-15/15-30/30-45 m. Size sigmas are for a KITTI car's size (the model scales them by size / car size).
# Fields not listed keep the defaults of DetectorProfile (sim/include/sim/detector/detector_profile.hpp).

name: pointrcnn-pedestrian
recall_max: 0.90  # M: recall 0.875 at 0-15 m, 0.883 unoccluded
points_at_half_recall: 35.0  # M: recall 0.72 / 0.40 at 15-30 / 30-45 m (few points)
occlusion_recall_drop: 0.4  # M: recall 0.883 (occluded 0) vs 0.456 (occluded 2), the rest of the drop from the points occlusion removes
center_sigma_across_m: 0.05  # M: 0.059 / 0.066 / 0.102 m
center_sigma_across_per_m: 0.0012
center_sigma_along_m: 0.05  # M: 0.056 / 0.064 / 0.076 m
center_sigma_along_per_m: 0.0007
center_sigma_z_m: 0.05  # M: 0.056 / 0.061 / 0.097 m
center_sigma_z_per_m: 0.001
length_sigma_m: 0.60  # M: 0.144 m at length 0.93 m (scale 0.24)
length_sigma_per_m: 0.0
width_sigma_m: 0.27  # M: 0.124 m at width 0.76 m (scale 0.46)
height_sigma_m: 0.076  # M: 0.087 m at height 1.76 m (scale 1.15)
yaw_sigma_rad: 0.19  # M: 0.209 rad (a person's heading is ill-defined)
yaw_sigma_per_m: 0.001
yaw_flip_rate: 0.04  # M: 4.0 %
center_error_corr: 0.7  # as the car detector (not measured per class)
score_offset: 1.2  # with gain and noise: TP raw 5/50/95 % 1.4/4.7/6.6 (M)
score_iou_gain: 4.0
score_noise_sigma: 0.55
raw_score_kind: linear
raw_score_scale: 2.0  # the car detector's scale
raw_score_offset: 2.683133  # AB3DMOT get_threshold(): PointRCNN Pedestrian
score_floor: -1.765  # M: raw floor -0.847 = 2 s + 2.683
fp_rate_per_frame: 2.25  # M: unmatched per frame (camera field of view)
fp_score_mean_excess: 0.78  # M: 1.56 raw / scale 2
fp_on_clutter_fraction: 0.8
