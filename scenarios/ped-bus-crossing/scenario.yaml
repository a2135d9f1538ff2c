# VRU occlusion (issue 20): pedestrians walk along the sidewalk behind a bus stopped short of a
# signalised junction and cross in front of it, while the ego waits on red in the lane beside the
# bus; others cross towards the bus and walk on behind it. North-south traffic passes in front.
name: ped-bus-crossing
description: Ego waits on red beside a stopped bus; pedestrians walk behind the bus and cross in front of it.
sumo:
  net: vru.net.xml
  routes: bus.rou.xml
ego: ego
duration_s: 40
seed: 41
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
# `slammot run ped-bus-crossing --method all --frames 350` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.43, hota_min: 0.44, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.4814 / 0.4934 / 5 / 0.022
  conf-pred: {mota_min: -0.17, hota_min: 0.36, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured -0.1146 / 0.4132 / 5 / 0.022
  fg3dmot:   {mota_min: 0.45, hota_min: 0.40, idsw_max: 33, ate_rmse_max_m: 0.23}  # measured 0.5051 / 0.4566 / 23 / 0.022
  ab3dmot:   {mota_min: 0.18, hota_min: 0.20, idsw_max: 126, ate_rmse_max_m: 0.23}  # measured 0.2355 / 0.2594 / 94 / 0.020
  separate:  {mota_min: 0.43, hota_min: 0.44, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.4814 / 0.4935 / 5 / 0.021
  classes:
    car:
      conf:      {mota_min: -0.17, hota_min: 0.37, idsw_max: 5}  # measured -0.1181 / 0.4284 / 1
      conf-pred: {mota_min: -1.35, hota_min: 0.28, idsw_max: 5}  # measured -1.2938 / 0.3312 / 1
      fg3dmot:   {mota_min: -0.04, hota_min: 0.39, idsw_max: 5}  # measured 0.0192 / 0.4456 / 1
      ab3dmot:   {mota_min: -0.54, hota_min: 0.22, idsw_max: 16}  # measured -0.4836 / 0.2744 / 10
      separate:  {mota_min: -0.17, hota_min: 0.37, idsw_max: 5}  # measured -0.1181 / 0.4286 / 1
    pedestrian:
      conf:      {mota_min: 0.79, hota_min: 0.47, idsw_max: 9}  # measured 0.8473 / 0.5243 / 4
      conf-pred: {mota_min: 0.56, hota_min: 0.42, idsw_max: 9}  # measured 0.6167 / 0.4765 / 4
      fg3dmot:   {mota_min: 0.75, hota_min: 0.39, idsw_max: 32}  # measured 0.8030 / 0.4498 / 22
      ab3dmot:   {mota_min: 0.62, hota_min: 0.19, idsw_max: 113}  # measured 0.6732 / 0.2405 / 84
      separate:  {mota_min: 0.79, hota_min: 0.47, idsw_max: 9}  # measured 0.8473 / 0.5243 / 4
# END expected
