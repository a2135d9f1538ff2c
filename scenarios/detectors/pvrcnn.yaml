# PV-RCNN-like detector profile (the emulator's default; equal to detectorProfileByName("pvrcnn"),
# checked by tests/detector). Scores in [0, 1].
#
# Model (sim/include/sim/detector/detector_model.hpp, docs/simulation.md):
#   p_det = recall_max * sigmoid(k (log(n+1) - log(n50+1))) * (1 - drop (1 - vf)), 0 at 0 points
#   centre sigma = (base + per_m * range) * (1 + gain (1 - vf)), along / across the ray, AR(1) in time
#   score s = offset + iou_gain (IoU - iou_ref) + points_gain min(log((n+1)/(n50+1)), sat) + AR(1) noise
#   confidence = sigmoid(s); raw score = mapping(s) per raw_score_kind; false positives s = floor + Exp(mean)
# Field units: _m metres, _per_m per metre of range, _rad radians, rates per frame unless said.

name: pvrcnn
raw_score_kind: sigmoid  # PV-RCNN scores are in [0, 1]
recall_max: 0.97  # ordered above PointRCNN by KITTI car 3D AP moderate 81.43 vs 75.76 (PV-RCNN paper, test set); value assumed
points_at_half_recall: 5.0  # n50 [points]; simulation-stack.md 4.2: n50 ~ 5-10
recall_slope: 2.5  # k per log(points+1): rises through 5-20 points, saturates above ~50-100 (simulation-stack.md 4.2)
occlusion_recall_drop: 0.25  # p *= 1 - drop (1 - vf); M: PointRCNN recall 0.92 (KITTI occluded 0) vs 0.67 (occluded 3)
detection_latent_corr: 0.6  # frame-to-frame correlation of the point-driven draw (assumption; PEM: errors correlated in time)
max_range_m: 100.0  # [m] no detections beyond (KITTI labels reach ~80 m)
center_sigma_across_m: 0.045  # [m] PointRCNN measurement x 0.8 (assumption from the AP ordering)
center_sigma_across_per_m: 0.0009  # [m/m] x 0.8
center_sigma_along_m: 0.032  # [m] x 0.8
center_sigma_along_per_m: 0.0034  # [m/m] x 0.8
center_sigma_z_m: 0.045  # [m] x 0.8
center_sigma_z_per_m: 0.0008  # [m/m] x 0.8
occlusion_sigma_gain: 1.0  # sigmas x (1 + gain (1 - vf)); M: across-ray sigma 0.069 m (occluded 0) vs 0.119 m (occluded 2)
occlusion_bias_fraction: 0.5  # pull toward the visible returns at vf = 0 (assumption; PEM lists occlusion bias)
occlusion_bias_below_visible: 0.5  # no pull above this visible fraction (assumption)
center_error_corr: 0.75  # AR(1) per frame; M: lag-1 autocorrelation 0.71 along / 0.58 across the ray
length_sigma_m: 0.15  # [m] x 0.8
length_sigma_per_m: 0.0025  # [m/m] x 0.8
width_sigma_m: 0.08  # [m] x 0.8
height_sigma_m: 0.06  # [m] x 0.8
size_error_corr: 0.9  # AR(1) per frame of size errors (assumption: shape estimates drift slowly)
yaw_sigma_rad: 0.012  # [rad] x 0.8
yaw_sigma_per_m: 0.0006  # [rad/m] x 0.8
yaw_error_corr: 0.7  # AR(1) per frame of the small yaw error (assumption)
yaw_flip_rate: 0.015  # below PointRCNN's measured 1.8 % (assumption)
yaw_flip_mean_run_frames: 2.0  # [frames] mean flip episode (assumption)
score_offset: 2.2  # [logit] TP confidence median ~0.94 on the synthetic stream
score_iou_gain: 9.0  # [logit per IoU] IoU-guided confidence head (PV-RCNN paper): Spearman 0.68 on the synthetic stream
score_iou_ref: 0.8  # IoU at which the IoU term is zero
score_points_gain: 0.5  # logit per log point ratio (evidence term)
score_points_saturation: 2.0  # log point ratio cap (~7x n50)
score_noise_sigma: 1.0  # [logit]
score_noise_corr: 0.5  # AR(1) per frame of the score noise (assumption)
score_floor: -2.197  # [logit] logit(0.1): OpenPCDet kitti_models/pv_rcnn.yaml SCORE_THRESH 0.1
raw_score_scale: 1.0  # raw = confidence
raw_score_offset: 0.0
fp_rate_per_frame: 1.5  # below PointRCNN's measured 2.77 (assumption)
fp_on_clutter_fraction: 0.8  # share on building/obstacle returns or parked rows (simulation-stack.md 4: mostly on clutter)
fp_clutter_range_exponent: 2.0  # clutter picked with weight r^2: per square metre of clutter seen (docs/detector-false-positives.md)
fp_score_mean_excess: 0.9  # [logit] like PointRCNN's measured 0.915
fp_min_range_m: 3.0  # [m]
fp_max_range_m: 60.0  # [m]
duplicate_rate: 0.0  # second box per true detection (off by default; NMS removes most)
duplicate_score_drop: 2.0  # [logit] below the original
duplicate_sigma_m: 0.4  # [m] extra centre offset of the duplicate
