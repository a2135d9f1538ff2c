# VRU occlusion (issue 20): school run at a signalised junction. The ego waits on red in the left
# lane beside a queued van and car while a crowd of children and parents walks along the sidewalk
# behind the queue and crosses in front of it, children crossing the other way meet them on the
# crossing, and adults cross the north arm; north-south traffic passes in front.
name: school-crossing
description: Ego waits on red beside a queue; a crowd of children and parents crosses in front of it.
sumo:
  net: vru.net.xml
  routes: school.rou.xml
ego: ego
duration_s: 40
seed: 47
sensor: hdl64e
scene:
  buildings:
    from_blocks: {setback_m: 4, min_height_m: 8, max_height_m: 20, lot_length_m: 14}
  street_furniture: {pole_spacing_m: 18}
# Cars from PointRCNN's Car detector, pedestrians and cyclists from its Pedestrian and Cyclist
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md), with the persistent phantoms of
# each class on and the i.i.d. clutter cut to the singletons left once chains of two or more frames
# are phantoms (chain births minus multi-frame chain births per frame, `scripts/kitti-detector-stats`,
# train-minus-val: car 1.38, pedestrian 0.75, cyclist 0.31; docs/detector-false-positives.md).
detector:
  profile: pointrcnn
  fp_rate_per_frame: 1.38
  pedestrian_profile: {base: pointrcnn-pedestrian, fp_rate_per_frame: 0.75}
  cyclist_profile: {base: pointrcnn-cyclist, fp_rate_per_frame: 0.31}
  persistent_false_positives: {enabled: true}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 350 frames, measured 2026-12-17 with
# `slammot run school-crossing --method all --frames 350` (seed 47) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.58, hota_min: 0.31, idsw_max: 291, ate_rmse_max_m: 0.22}  # measured 0.6377 / 0.3618 / 221 / 0.010
  conf-pred: {mota_min: 0.69, hota_min: 0.33, idsw_max: 244, ate_rmse_max_m: 0.22}  # measured 0.7450 / 0.3840 / 185 / 0.011
  fg3dmot:   {mota_min: 0.70, hota_min: 0.32, idsw_max: 211, ate_rmse_max_m: 0.22}  # measured 0.7511 / 0.3705 / 160 / 0.009
  ab3dmot:   {mota_min: 0.59, hota_min: 0.18, idsw_max: 412, ate_rmse_max_m: 0.22}  # measured 0.6467 / 0.2363 / 314 / 0.011
  separate:  {mota_min: 0.58, hota_min: 0.31, idsw_max: 308, ate_rmse_max_m: 0.22}  # measured 0.6339 / 0.3602 / 234 / 0.010
  classes:
    car:
      conf:      {mota_min: 0.81, hota_min: 0.66, idsw_max: 5}  # measured 0.8624 / 0.7181 / 1
      conf-pred: {mota_min: 0.82, hota_min: 0.66, idsw_max: 5}  # measured 0.8704 / 0.7150 / 1
      fg3dmot:   {mota_min: 0.75, hota_min: 0.58, idsw_max: 41}  # measured 0.8075 / 0.6352 / 29
      ab3dmot:   {mota_min: 0.54, hota_min: 0.28, idsw_max: 62}  # measured 0.5974 / 0.3309 / 45
      separate:  {mota_min: 0.81, hota_min: 0.66, idsw_max: 5}  # measured 0.8624 / 0.7182 / 1
    pedestrian:
      conf:      {mota_min: 0.54, hota_min: 0.20, idsw_max: 289}  # measured 0.5989 / 0.2535 / 220
      conf-pred: {mota_min: 0.67, hota_min: 0.23, idsw_max: 243}  # measured 0.7233 / 0.2835 / 184
      fg3dmot:   {mota_min: 0.69, hota_min: 0.24, idsw_max: 174}  # measured 0.7414 / 0.2906 / 131
      ab3dmot:   {mota_min: 0.61, hota_min: 0.15, idsw_max: 353}  # measured 0.6603 / 0.2062 / 269
      separate:  {mota_min: 0.54, hota_min: 0.20, idsw_max: 306}  # measured 0.5944 / 0.2515 / 233
# END expected
