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
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md).
detector: {profile: pointrcnn, pedestrian_profile: pointrcnn-pedestrian, cyclist_profile: pointrcnn-cyclist}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 350 frames, measured 2026-12-17 with
# `slammot run ped-bus-crossing --method all --frames 350` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.85, hota_min: 0.52, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.9015 / 0.5730 / 5 / 0.021
  conf-pred: {mota_min: 0.87, hota_min: 0.53, idsw_max: 18, ate_rmse_max_m: 0.24}  # measured 0.9235 / 0.5815 / 11 / 0.023
  fg3dmot:   {mota_min: 0.84, hota_min: 0.43, idsw_max: 88, ate_rmse_max_m: 0.23}  # measured 0.8907 / 0.4895 / 65 / 0.023
  ab3dmot:   {mota_min: 0.75, hota_min: 0.29, idsw_max: 162, ate_rmse_max_m: 0.23}  # measured 0.8011 / 0.3421 / 122 / 0.023
  separate:  {mota_min: 0.85, hota_min: 0.52, idsw_max: 10, ate_rmse_max_m: 0.24}  # measured 0.9015 / 0.5729 / 5 / 0.023
  classes:
    car:
      conf:      {mota_min: 0.90, hota_min: 0.67, idsw_max: 5}  # measured 0.9536 / 0.7260 / 1
      conf-pred: {mota_min: 0.90, hota_min: 0.66, idsw_max: 5}  # measured 0.9549 / 0.7177 / 1
      fg3dmot:   {mota_min: 0.85, hota_min: 0.60, idsw_max: 36}  # measured 0.9091 / 0.6507 / 25
      ab3dmot:   {mota_min: 0.75, hota_min: 0.42, idsw_max: 52}  # measured 0.8083 / 0.4742 / 37
      separate:  {mota_min: 0.90, hota_min: 0.67, idsw_max: 5}  # measured 0.9536 / 0.7257 / 1
    pedestrian:
      conf:      {mota_min: 0.82, hota_min: 0.41, idsw_max: 9}  # measured 0.8732 / 0.4619 / 4
      conf-pred: {mota_min: 0.85, hota_min: 0.43, idsw_max: 16}  # measured 0.9065 / 0.4819 / 10
      fg3dmot:   {mota_min: 0.83, hota_min: 0.32, idsw_max: 55}  # measured 0.8806 / 0.3704 / 40
      ab3dmot:   {mota_min: 0.75, hota_min: 0.19, idsw_max: 114}  # measured 0.8013 / 0.2403 / 85
      separate:  {mota_min: 0.82, hota_min: 0.41, idsw_max: 9}  # measured 0.8732 / 0.4620 / 4
# END expected
