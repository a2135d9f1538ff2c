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
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md).
detector: {profile: pointrcnn, pedestrian_profile: pointrcnn-pedestrian, cyclist_profile: pointrcnn-cyclist}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 350 frames, measured 2026-12-17 with
# `slammot run school-crossing --method all --frames 350` (seed 47) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.21, hota_min: 0.24, idsw_max: 613, ate_rmse_max_m: 0.22}  # measured 0.2661 / 0.2961 / 469 / 0.008
  conf-pred: {mota_min: 0.47, hota_min: 0.26, idsw_max: 712, ate_rmse_max_m: 0.22}  # measured 0.5281 / 0.3170 / 545 / 0.009
  fg3dmot:   {mota_min: 0.68, hota_min: 0.30, idsw_max: 282, ate_rmse_max_m: 0.22}  # measured 0.7363 / 0.3566 / 214 / 0.008
  ab3dmot:   {mota_min: 0.62, hota_min: 0.18, idsw_max: 412, ate_rmse_max_m: 0.22}  # measured 0.6765 / 0.2393 / 314 / 0.009
  separate:  {mota_min: 0.23, hota_min: 0.25, idsw_max: 633, ate_rmse_max_m: 0.21}  # measured 0.2894 / 0.3021 / 484 / 0.008
  classes:
    car:
      conf:      {mota_min: 0.86, hota_min: 0.68, idsw_max: 3}  # measured 0.9173 / 0.7400 / 0
      conf-pred: {mota_min: 0.89, hota_min: 0.69, idsw_max: 3}  # measured 0.9444 / 0.7431 / 0
      fg3dmot:   {mota_min: 0.80, hota_min: 0.59, idsw_max: 41}  # measured 0.8551 / 0.6495 / 29
      ab3dmot:   {mota_min: 0.67, hota_min: 0.29, idsw_max: 62}  # measured 0.7240 / 0.3486 / 45
      separate:  {mota_min: 0.86, hota_min: 0.69, idsw_max: 3}  # measured 0.9173 / 0.7400 / 0
    pedestrian:
      conf:      {mota_min: 0.10, hota_min: 0.11, idsw_max: 613}  # measured 0.1535 / 0.1650 / 469
      conf-pred: {mota_min: 0.40, hota_min: 0.14, idsw_max: 712}  # measured 0.4561 / 0.1906 / 545
      fg3dmot:   {mota_min: 0.66, hota_min: 0.22, idsw_max: 244}  # measured 0.7158 / 0.2714 / 185
      ab3dmot:   {mota_min: 0.61, hota_min: 0.15, idsw_max: 353}  # measured 0.6695 / 0.2071 / 269
      separate:  {mota_min: 0.13, hota_min: 0.12, idsw_max: 633}  # measured 0.1809 / 0.1738 / 484
# END expected
