# PointRCNN-like detector profile (equal to detectorProfileByName("pointrcnn"), checked by tests/detector).
# Scores are unbounded logits. M = measured here by matching AB3DMOT's PointRCNN KITTI val detections
# (/work/shared/kitti/detections/pointrcnn_val/Car, xinshuoweng/AB3DMOT @ 61f3bd7) to label_02 cars of the
# 11 val sequences (3908 frames, 9550 GT cars) at 3D IoU >= 0.5, greedy by score; errors in the camera
# ground plane split along/across the camera ray. Unmatched boxes near Vans/DontCare are not counted.
#
# Model (sim/include/sim/detector/detector_model.hpp, docs/simulation.md):
#   p_det = recall_max * sigmoid(k (log(n+1) - log(n50+1))) * (1 - drop (1 - vf)), 0 at 0 points
#   centre sigma = (base + per_m * range) * (1 + gain (1 - vf)), along / across the ray, AR(1) in time
#   score s = offset + iou_gain (IoU - iou_ref) + points_gain min(log((n+1)/(n50+1)), sat) + AR(1) noise
#   confidence = sigmoid(s); raw score = mapping(s) per raw_score_kind; false positives s = floor + Exp(mean)
# Field units: _m metres, _per_m per metre of range, _rad radians, rates per frame unless said.

name: pointrcnn
raw_score_kind: linear  # PointRCNN writes unbounded logits (KITTI files: about -0.9 .. 16)
recall_max: 0.95  # M: recall 0.91 over all KITTI val cars at IoU 0.5; 0.95 when fully visible and dense
points_at_half_recall: 8.0  # n50 [points]; simulation-stack.md 4.2: n50 ~ 5-10
recall_slope: 2.5  # k per log(points+1): rises through 5-20 points, saturates above ~50-100 (simulation-stack.md 4.2)
occlusion_recall_drop: 0.25  # p *= 1 - drop (1 - vf); M: PointRCNN recall 0.92 (KITTI occluded 0) vs 0.67 (occluded 3)
detection_latent_corr: 0.6  # frame-to-frame correlation of the point-driven draw (assumption; PEM: errors correlated in time)
max_range_m: 100.0  # [m] no detections beyond (KITTI labels reach ~80 m)
center_sigma_across_m: 0.055  # [m] M: across-ray sigma 0.062/0.078/0.092/0.114 m at 0-15/15-30/30-45/45-90 m
center_sigma_across_per_m: 0.0011  # [m/m] M: same fit
center_sigma_along_m: 0.04  # [m] M: along-ray sigma 0.077/0.115/0.183/0.278 m at the same ranges
center_sigma_along_per_m: 0.0042  # [m/m] M: same fit
center_sigma_z_m: 0.055  # [m] M: 0.064 .. 0.113 m
center_sigma_z_per_m: 0.001  # [m/m] M
occlusion_sigma_gain: 1.0  # sigmas x (1 + gain (1 - vf)); M: across-ray sigma 0.069 m (occluded 0) vs 0.119 m (occluded 2)
occlusion_bias_fraction: 0.5  # pull toward the visible returns at vf = 0 (assumption; PEM lists occlusion bias)
occlusion_bias_below_visible: 0.5  # no pull above this visible fraction (assumption)
center_error_corr: 0.7  # M: lag-1 autocorrelation 0.71 along / 0.58 across the ray
length_sigma_m: 0.19  # [m] M: 0.22 .. 0.38 m (length > width: Chiu et al. KITTI 0.34 vs 0.10)
length_sigma_per_m: 0.003  # [m/m] M
width_sigma_m: 0.1  # [m] M: 0.10 m at all ranges
height_sigma_m: 0.075  # [m] M: 0.073 .. 0.114 m
size_error_corr: 0.9  # AR(1) per frame of size errors (assumption: shape estimates drift slowly)
yaw_sigma_rad: 0.015  # [rad] M: 0.021 .. 0.054 rad without flips
yaw_sigma_per_m: 0.0007  # [rad/m] M
yaw_error_corr: 0.7  # AR(1) per frame of the small yaw error (assumption)
yaw_flip_rate: 0.018  # M: 1.8 % of matched boxes off by ~pi
yaw_flip_mean_run_frames: 2.0  # [frames] mean flip episode (assumption)
score_offset: 2.7  # [logit] with gain/noise: TP raw 5/50/95 % = 2.4/8.5/13.3 (M: 2.4/8.9/13.3)
score_iou_gain: 8.0  # [logit per IoU] Spearman(conf, IoU) 0.61 on TPs of the synthetic stream (M: 0.63)
score_iou_ref: 0.8  # IoU at which the IoU term is zero
score_points_gain: 0.5  # logit per log point ratio (evidence term)
score_points_saturation: 2.0  # log point ratio cap (~7x n50)
score_noise_sigma: 1.1  # [logit]
score_noise_corr: 0.5  # AR(1) per frame of the score noise (assumption)
score_floor: -2.045  # [logit] M: lowest raw score -0.85 = 2 s + 3.24
raw_score_scale: 2.0  # M: raw = 2 s + 3.24 spreads TPs like the real files
raw_score_offset: 3.240738  # AB3DMOT get_threshold(): PointRCNN KITTI Car operating point 3.240738 -> confidence 0.5
fp_rate_per_frame: 2.8  # M: 2.77 unmatched boxes per frame above the output floor (camera field of view)
fp_on_clutter_fraction: 0.8  # share on building/obstacle returns or parked rows (simulation-stack.md 4: mostly on clutter)
fp_score_mean_excess: 0.915  # [logit] M: FP raw - floor ~ Exponential(mean 1.83) -> 1.83 / 2
fp_min_range_m: 3.0  # [m]
fp_max_range_m: 60.0  # [m]
duplicate_rate: 0.0  # second box per true detection (off by default; NMS removes most)
duplicate_score_drop: 2.0  # [logit] below the original
duplicate_sigma_m: 0.4  # [m] extra centre offset of the duplicate
