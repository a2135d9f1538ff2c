# VRU occlusion (issue 20): school run at a signalised junction. The ego waits on red in the left
# lane beside a queued van and car while a crowd of children and parents walks along the sidewalk
# behind the queue and crosses in front of it, children crossing the other way meet them on the
# crossing, and adults cross the north arm; older pupils cycle in the bike lane beside the queue
# and north across the junction; north-south traffic passes in front.
name: school-crossing
description: Ego waits on red beside a queue; a crowd of children and parents crosses in front of it, pupils cycle past.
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
  conf:      {mota_min: 0.55, hota_min: 0.36, idsw_max: 221, ate_rmse_max_m: 0.22}  # measured 0.6030 / 0.4157 / 167 / 0.010
  conf-pred: {mota_min: 0.28, hota_min: 0.33, idsw_max: 197, ate_rmse_max_m: 0.22}  # measured 0.3340 / 0.3868 / 149 / 0.011
  fg3dmot:   {mota_min: 0.48, hota_min: 0.37, idsw_max: 150, ate_rmse_max_m: 0.22}  # measured 0.5333 / 0.4237 / 113 / 0.011
  ab3dmot:   {mota_min: 0.34, hota_min: 0.25, idsw_max: 378, ate_rmse_max_m: 0.22}  # measured 0.3923 / 0.3038 / 288 / 0.011
  separate:  {mota_min: 0.54, hota_min: 0.36, idsw_max: 222, ate_rmse_max_m: 0.22}  # measured 0.5973 / 0.4130 / 168 / 0.011
  classes:
    car:
      conf:      {mota_min: -0.17, hota_min: 0.46, idsw_max: 3}  # measured -0.1107 / 0.5135 / 0
      conf-pred: {mota_min: -0.89, hota_min: 0.38, idsw_max: 3}  # measured -0.8398 / 0.4368 / 0
      fg3dmot:   {mota_min: -0.09, hota_min: 0.47, idsw_max: 3}  # measured -0.0364 / 0.5240 / 0
      ab3dmot:   {mota_min: -0.36, hota_min: 0.35, idsw_max: 18}  # measured -0.3066 / 0.4022 / 11
      separate:  {mota_min: -0.17, hota_min: 0.46, idsw_max: 3}  # measured -0.1107 / 0.5134 / 0
    pedestrian:
      conf:      {mota_min: 0.68, hota_min: 0.29, idsw_max: 217}  # measured 0.7345 / 0.3431 / 164
      conf-pred: {mota_min: 0.50, hota_min: 0.28, idsw_max: 193}  # measured 0.5505 / 0.3320 / 146
      fg3dmot:   {mota_min: 0.59, hota_min: 0.31, idsw_max: 144}  # measured 0.6451 / 0.3627 / 108
      ab3dmot:   {mota_min: 0.47, hota_min: 0.18, idsw_max: 341}  # measured 0.5283 / 0.2391 / 260
      separate:  {mota_min: 0.67, hota_min: 0.28, idsw_max: 218}  # measured 0.7270 / 0.3390 / 165
    cyclist:
      conf:      {mota_min: 0.52, hota_min: 0.50, idsw_max: 7}  # measured 0.5745 / 0.5579 / 3
      conf-pred: {mota_min: 0.23, hota_min: 0.45, idsw_max: 7}  # measured 0.2846 / 0.5037 / 3
      fg3dmot:   {mota_min: 0.41, hota_min: 0.47, idsw_max: 10}  # measured 0.4625 / 0.5251 / 5
      ab3dmot:   {mota_min: 0.26, hota_min: 0.35, idsw_max: 26}  # measured 0.3144 / 0.4036 / 17
      separate:  {mota_min: 0.52, hota_min: 0.50, idsw_max: 7}  # measured 0.5745 / 0.5580 / 3
# END expected
