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
recall_max: 1.0  # F: fitted to `slammot fidelity` rows, PointRCNN train-minus-val (near cars; the config adds random_miss_rate)
points_at_half_recall: 3.0  # F: fitted to `slammot fidelity` rows, PointRCNN train-minus-val (recall of occluded cars, the fewest points)
recall_slope: 2.5  # k per log(points+1): rises through 5-20 points, saturates above ~50-100 (simulation-stack.md 4.2)
occlusion_recall_drop: 0.0  # the points occlusion removes carry the drop (no second one)
detection_latent_corr: 0.6  # frame-to-frame correlation of the point-driven draw (assumption; PEM: errors correlated in time)
max_range_m: 100.0  # [m] no detections beyond (KITTI labels reach ~80 m)
scope_half_length_m: 70.4  # PointRCNN's KITTI point-cloud scope (PC_AREA_SCOPE): 0-70.4 m ahead, mirrored behind
scope_half_width_m: 40.0  # and 40 m to either side
center_sigma_across_m: 0.021  # F: fitted to `slammot fidelity` rows, PointRCNN train-minus-val (least squares over the range bins)
center_sigma_across_per_m: 0.0016  # F
center_sigma_along_m: 0.041  # F
center_sigma_along_per_m: 0.0026  # F
center_sigma_z_m: 0.055  # [m] M: 0.064 .. 0.113 m
center_sigma_z_per_m: 0.001  # [m/m] M
occlusion_sigma_gain: 0.0  # the sigmas are fitted over all cars, occluded ones too: no second occlusion factor
occlusion_bias_fraction: 0.0  # the fitted sigmas hold the occlusion errors: no extra pull either
occlusion_bias_below_visible: 0.5  # no pull above this visible fraction (assumption)
center_error_corr: 0.65  # F: one coefficient between the along- and across-ray lag-1
length_sigma_m: 0.228  # F (one marginal row: no range trend fitted)
length_sigma_per_m: 0.0
width_sigma_m: 0.07  # F
height_sigma_m: 0.071  # F
size_error_corr: 0.9  # AR(1) per frame of size errors (assumption: shape estimates drift slowly)
yaw_sigma_rad: 0.024  # F: flips folded
yaw_sigma_per_m: 0.0
yaw_error_corr: 0.17  # F: lag-1 autocorrelation of the small yaw error
yaw_flip_rate: 0.033  # F
yaw_flip_mean_run_frames: 2.0  # [frames] mean flip episode (assumption)
score_offset: 2.3  # F with the gains and noise: TP raw score quantiles, Spearman(score, IoU)
score_iou_gain: 12.0  # F
score_iou_ref: 0.8  # IoU at which the IoU term is zero
score_points_gain: 0.7  # F: cars with fewer points than a confident detection score low
score_points_saturation: 1.0
score_noise_sigma: 1.1  # F
score_noise_corr: 0.5  # AR(1) per frame of the score noise (assumption)
score_floor: -2.045  # [logit] M: lowest raw score -0.85 = 2 s + 3.24
raw_score_scale: 2.0  # M: raw = 2 s + 3.24 spreads TPs like the real files
raw_score_offset: 3.240738  # AB3DMOT get_threshold(): PointRCNN KITTI Car operating point 3.240738 -> confidence 0.5
fp_rate_per_frame: 1.007  # single-box false-positive ghosts in the camera view (the persistent phantoms, on in this profile, are the rest; 2.54 all of them)
score_points_ref: 30.0  # F: the points that log ratio is taken against
fp_rate_fov_deg: 80.0  # the rates are counted in the camera view; drawn x 360 / 80 per sweep
fp_on_clutter_fraction: 0.8  # share on building/obstacle returns or parked rows (simulation-stack.md 4: mostly on clutter)
fp_clutter_range_exponent: 2.25  # clutter picked with weight r^2.25 (2: per square metre of clutter seen; F: the range quantiles with ghost-long phantoms, docs/detector-false-positives.md)
fp_score_mean_excess: 0.622  # [logit] M: single-box ghosts (the i.i.d. part) raw - floor ~ Exponential(mean 1.244) -> 1.244 / 2
fp_min_range_m: 3.0  # [m]
fp_max_range_m: 70.0  # F: false positives' range
duplicate_rate: 0.0  # second box per true detection (off by default; NMS removes most)
duplicate_score_drop: 2.0  # [logit] below the original
duplicate_sigma_m: 0.4  # [m] extra centre offset of the duplicate
