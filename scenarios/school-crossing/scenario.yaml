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
  conf:      {mota_min: 0.53, hota_min: 0.34, idsw_max: 211, ate_rmse_max_m: 0.22}  # measured 0.5887 / 0.3939 / 160 / 0.014
  conf-pred: {mota_min: 0.17, hota_min: 0.30, idsw_max: 222, ate_rmse_max_m: 0.23}  # measured 0.2266 / 0.3598 / 168 / 0.016
  fg3dmot:   {mota_min: 0.60, hota_min: 0.38, idsw_max: 131, ate_rmse_max_m: 0.22}  # measured 0.6503 / 0.4311 / 98 / 0.012
  ab3dmot:   {mota_min: 0.39, hota_min: 0.24, idsw_max: 336, ate_rmse_max_m: 0.22}  # measured 0.4439 / 0.2938 / 256 / 0.008
  separate:  {mota_min: 0.54, hota_min: 0.35, idsw_max: 195, ate_rmse_max_m: 0.22}  # measured 0.5948 / 0.4057 / 147 / 0.010
  classes:
    car:
      conf:      {mota_min: -0.22, hota_min: 0.45, idsw_max: 3}  # measured -0.1646 / 0.5069 / 0
      conf-pred: {mota_min: -1.79, hota_min: 0.32, idsw_max: 3}  # measured -1.7349 / 0.3780 / 0
      fg3dmot:   {mota_min: 0.02, hota_min: 0.49, idsw_max: 3}  # measured 0.0736 / 0.5407 / 0
      ab3dmot:   {mota_min: -0.73, hota_min: 0.30, idsw_max: 26}  # measured -0.6737 / 0.3509 / 17
      separate:  {mota_min: -0.29, hota_min: 0.44, idsw_max: 3}  # measured -0.2374 / 0.4979 / 0
    pedestrian:
      conf:      {mota_min: 0.69, hota_min: 0.29, idsw_max: 211}  # measured 0.7463 / 0.3489 / 160
      conf-pred: {mota_min: 0.59, hota_min: 0.29, idsw_max: 222}  # measured 0.6406 / 0.3485 / 168
      fg3dmot:   {mota_min: 0.72, hota_min: 0.34, idsw_max: 131}  # measured 0.7723 / 0.3911 / 98
      ab3dmot:   {mota_min: 0.62, hota_min: 0.21, idsw_max: 314}  # measured 0.6706 / 0.2667 / 239
      separate:  {mota_min: 0.72, hota_min: 0.31, idsw_max: 195}  # measured 0.7709 / 0.3677 / 147
# END expected
