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
# `slammot run school-crossing --method all --frames 350` (seed 47) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.54, hota_min: 0.34, idsw_max: 205, ate_rmse_max_m: 0.22}  # measured 0.5983 / 0.3962 / 155 / 0.011
  conf-pred: {mota_min: 0.23, hota_min: 0.32, idsw_max: 187, ate_rmse_max_m: 0.22}  # measured 0.2869 / 0.3706 / 141 / 0.012
  fg3dmot:   {mota_min: 0.45, hota_min: 0.35, idsw_max: 132, ate_rmse_max_m: 0.22}  # measured 0.5077 / 0.4097 / 99 / 0.010
  ab3dmot:   {mota_min: 0.32, hota_min: 0.23, idsw_max: 335, ate_rmse_max_m: 0.22}  # measured 0.3734 / 0.2875 / 255 / 0.012
  separate:  {mota_min: 0.54, hota_min: 0.34, idsw_max: 211, ate_rmse_max_m: 0.22}  # measured 0.5956 / 0.3979 / 160 / 0.012
  classes:
    car:
      conf:      {mota_min: -0.12, hota_min: 0.47, idsw_max: 3}  # measured -0.0663 / 0.5200 / 0
      conf-pred: {mota_min: -0.94, hota_min: 0.38, idsw_max: 3}  # measured -0.8820 / 0.4340 / 0
      fg3dmot:   {mota_min: -0.11, hota_min: 0.47, idsw_max: 3}  # measured -0.0517 / 0.5222 / 0
      ab3dmot:   {mota_min: -0.39, hota_min: 0.33, idsw_max: 24}  # measured -0.3314 / 0.3811 / 16
      separate:  {mota_min: -0.12, hota_min: 0.47, idsw_max: 3}  # measured -0.0655 / 0.5204 / 0
    pedestrian:
      conf:      {mota_min: 0.70, hota_min: 0.30, idsw_max: 205}  # measured 0.7512 / 0.3510 / 155
      conf-pred: {mota_min: 0.51, hota_min: 0.29, idsw_max: 187}  # measured 0.5696 / 0.3452 / 141
      fg3dmot:   {mota_min: 0.60, hota_min: 0.32, idsw_max: 132}  # measured 0.6598 / 0.3739 / 99
      ab3dmot:   {mota_min: 0.51, hota_min: 0.20, idsw_max: 314}  # measured 0.5627 / 0.2552 / 239
      separate:  {mota_min: 0.69, hota_min: 0.30, idsw_max: 211}  # measured 0.7479 / 0.3531 / 160
# END expected
