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
# train-minus-val: car 1.38, pedestrian 0.75, cyclist 0.31, in the camera view; the profiles draw them
# x 360 / 80 per sweep; docs/detector-false-positives.md).
detector:
  profile: pointrcnn
  fp_rate_per_frame: 1.38
  pedestrian_profile: {base: pointrcnn-pedestrian, fp_rate_per_frame: 0.75}
  cyclist_profile: {base: pointrcnn-cyclist, fp_rate_per_frame: 0.31}
  persistent_false_positives: {enabled: true}
# The tracker runs with its own defaults, as on the KITTI replay (beta 80, report rule 0.7): the
# emulator hands it c_det = sigmoid(raw) for PointRCNN's logits, the confidence the replay gives
# the same raw score (docs/simulation.md, "Scores"), so nothing is re-tuned for the bench.
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 350 frames, measured 2026-12-17 with
# `slammot run school-crossing --method all --frames 350` (seed 47) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.55, hota_min: 0.33, idsw_max: 191, ate_rmse_max_m: 0.22}  # measured 0.6030 / 0.3870 / 144 / 0.009
  conf-pred: {mota_min: 0.27, hota_min: 0.30, idsw_max: 197, ate_rmse_max_m: 0.22}  # measured 0.3266 / 0.3551 / 149 / 0.009
  fg3dmot:   {mota_min: 0.63, hota_min: 0.36, idsw_max: 136, ate_rmse_max_m: 0.22}  # measured 0.6835 / 0.4107 / 102 / 0.009
  ab3dmot:   {mota_min: 0.43, hota_min: 0.23, idsw_max: 341, ate_rmse_max_m: 0.22}  # measured 0.4851 / 0.2862 / 260 / 0.008
  separate:  {mota_min: 0.54, hota_min: 0.34, idsw_max: 193, ate_rmse_max_m: 0.22}  # measured 0.5995 / 0.3911 / 146 / 0.009
  classes:
    car:
      conf:      {mota_min: -0.45, hota_min: 0.42, idsw_max: 3}  # measured -0.3960 / 0.4798 / 0
      conf-pred: {mota_min: -1.68, hota_min: 0.33, idsw_max: 3}  # measured -1.6252 / 0.3841 / 0
      fg3dmot:   {mota_min: -0.03, hota_min: 0.48, idsw_max: 3}  # measured 0.0264 / 0.5337 / 0
      ab3dmot:   {mota_min: -0.78, hota_min: 0.29, idsw_max: 26}  # measured -0.7269 / 0.3491 / 17
      separate:  {mota_min: -0.43, hota_min: 0.43, idsw_max: 3}  # measured -0.3734 / 0.4824 / 0
    pedestrian:
      conf:      {mota_min: 0.73, hota_min: 0.28, idsw_max: 191}  # measured 0.7881 / 0.3390 / 144
      conf-pred: {mota_min: 0.65, hota_min: 0.28, idsw_max: 197}  # measured 0.7015 / 0.3300 / 149
      fg3dmot:   {mota_min: 0.75, hota_min: 0.30, idsw_max: 136}  # measured 0.8091 / 0.3587 / 102
      ab3dmot:   {mota_min: 0.66, hota_min: 0.20, idsw_max: 319}  # measured 0.7128 / 0.2508 / 243
      separate:  {mota_min: 0.73, hota_min: 0.29, idsw_max: 193}  # measured 0.7801 / 0.3439 / 146
# END expected
