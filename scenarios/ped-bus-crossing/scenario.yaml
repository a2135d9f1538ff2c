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
# detectors (profiles measured on KITTI, eval/BENCHMARKS.md), with the persistent phantoms of each
# class on and the i.i.d. clutter the single-box ghosts left once ghosts of two or more boxes are
# phantoms (`scripts/kitti-detector-stats`; docs/detector-false-positives.md).
detector:
  profile: pointrcnn
  pedestrian_profile: pointrcnn-pedestrian
  cyclist_profile: pointrcnn-cyclist
  persistent_false_positives: {enabled: true}
# The tracker runs with its own defaults, as on the KITTI replay (beta 80, report rule 0.7): the
# emulator hands it c_det = sigmoid(raw) for PointRCNN's logits, the confidence the replay gives
# the same raw score (docs/simulation.md, "Scores"), so nothing is re-tuned for the bench.
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 350 frames, measured 2026-12-18 with
# `slammot run ped-bus-crossing --method all --frames 350` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.38, hota_min: 0.45, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.4331 / 0.5049 / 5 / 0.017
  conf-pred: {mota_min: -0.20, hota_min: 0.37, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured -0.1463 / 0.4263 / 5 / 0.016
  fg3dmot:   {mota_min: 0.10, hota_min: 0.37, idsw_max: 35, ate_rmse_max_m: 0.23}  # measured 0.1518 / 0.4220 / 24 / 0.018
  ab3dmot:   {mota_min: -0.06, hota_min: 0.19, idsw_max: 123, ate_rmse_max_m: 0.23}  # measured -0.0083 / 0.2495 / 92 / 0.017
  separate:  {mota_min: 0.38, hota_min: 0.45, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.4331 / 0.5049 / 5 / 0.016
  classes:
    car:
      conf:      {mota_min: -0.01, hota_min: 0.39, idsw_max: 5}  # measured 0.0432 / 0.4491 / 1
      conf-pred: {mota_min: -0.59, hota_min: 0.33, idsw_max: 5}  # measured -0.5340 / 0.3844 / 1
      fg3dmot:   {mota_min: -0.09, hota_min: 0.38, idsw_max: 5}  # measured -0.0364 / 0.4378 / 1
      ab3dmot:   {mota_min: -0.27, hota_min: 0.24, idsw_max: 16}  # measured -0.2198 / 0.2932 / 10
      separate:  {mota_min: -0.01, hota_min: 0.39, idsw_max: 5}  # measured 0.0432 / 0.4492 / 1
    pedestrian:
      conf:      {mota_min: 0.66, hota_min: 0.48, idsw_max: 9}  # measured 0.7154 / 0.5337 / 4
      conf-pred: {mota_min: 0.18, hota_min: 0.40, idsw_max: 9}  # measured 0.2318 / 0.4530 / 4
      fg3dmot:   {mota_min: 0.31, hota_min: 0.36, idsw_max: 33}  # measured 0.3663 / 0.4118 / 23
      ab3dmot:   {mota_min: 0.20, hota_min: 0.17, idsw_max: 110}  # measured 0.2509 / 0.2242 / 82
      separate:  {mota_min: 0.66, hota_min: 0.48, idsw_max: 9}  # measured 0.7154 / 0.5337 / 4
# END expected
