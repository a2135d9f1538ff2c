# VRU occlusion (issue 20): pedestrians walk along the sidewalk behind a bus stopped short of a
# signalised junction and cross in front of it, while the ego waits on red in the lane beside the
# bus; others cross towards the bus and walk on behind it, and cyclists pass the bus on its kerb
# side, hidden by it. North-south traffic passes in front.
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
  conf:      {mota_min: 0.43, hota_min: 0.46, idsw_max: 23, ate_rmse_max_m: 0.22}  # measured 0.4822 / 0.5174 / 15 / 0.015
  conf-pred: {mota_min: -0.19, hota_min: 0.38, idsw_max: 23, ate_rmse_max_m: 0.23}  # measured -0.1320 / 0.4343 / 15 / 0.018
  fg3dmot:   {mota_min: 0.15, hota_min: 0.39, idsw_max: 49, ate_rmse_max_m: 0.23}  # measured 0.2060 / 0.4415 / 35 / 0.018
  ab3dmot:   {mota_min: -0.22, hota_min: 0.23, idsw_max: 144, ate_rmse_max_m: 0.23}  # measured -0.1694 / 0.2800 / 108 / 0.017
  separate:  {mota_min: 0.43, hota_min: 0.46, idsw_max: 23, ate_rmse_max_m: 0.23}  # measured 0.4829 / 0.5176 / 15 / 0.019
  classes:
    car:
      conf:      {mota_min: -0.21, hota_min: 0.43, idsw_max: 3}  # measured -0.1538 / 0.4808 / 0
      conf-pred: {mota_min: -1.22, hota_min: 0.33, idsw_max: 3}  # measured -1.1634 / 0.3883 / 0
      fg3dmot:   {mota_min: -0.53, hota_min: 0.39, idsw_max: 3}  # measured -0.4799 / 0.4437 / 0
      ab3dmot:   {mota_min: -1.04, hota_min: 0.22, idsw_max: 18}  # measured -0.9866 / 0.2799 / 11
      separate:  {mota_min: -0.21, hota_min: 0.43, idsw_max: 3}  # measured -0.1508 / 0.4812 / 0
    pedestrian:
      conf:      {mota_min: 0.63, hota_min: 0.42, idsw_max: 20}  # measured 0.6825 / 0.4761 / 13
      conf-pred: {mota_min: 0.10, hota_min: 0.35, idsw_max: 20}  # measured 0.1532 / 0.4002 / 13
      fg3dmot:   {mota_min: 0.34, hota_min: 0.31, idsw_max: 46}  # measured 0.3987 / 0.3616 / 33
      ab3dmot:   {mota_min: 0.04, hota_min: 0.16, idsw_max: 118}  # measured 0.0955 / 0.2129 / 88
      separate:  {mota_min: 0.63, hota_min: 0.42, idsw_max: 20}  # measured 0.6825 / 0.4761 / 13
    cyclist:
      conf:      {mota_min: 0.72, hota_min: 0.60, idsw_max: 6}  # measured 0.7718 / 0.6545 / 2
      conf-pred: {mota_min: 0.40, hota_min: 0.53, idsw_max: 6}  # measured 0.4564 / 0.5843 / 2
      fg3dmot:   {mota_min: 0.53, hota_min: 0.56, idsw_max: 6}  # measured 0.5882 / 0.6107 / 2
      ab3dmot:   {mota_min: 0.13, hota_min: 0.35, idsw_max: 15}  # measured 0.1805 / 0.4087 / 9
      separate:  {mota_min: 0.72, hota_min: 0.60, idsw_max: 6}  # measured 0.7718 / 0.6550 / 2
# END expected
