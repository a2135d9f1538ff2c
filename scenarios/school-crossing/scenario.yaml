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
  conf:      {mota_min: 0.55, hota_min: 0.37, idsw_max: 208, ate_rmse_max_m: 0.22}  # measured 0.6059 / 0.4263 / 157 / 0.011
  conf-pred: {mota_min: 0.18, hota_min: 0.32, idsw_max: 221, ate_rmse_max_m: 0.22}  # measured 0.2376 / 0.3768 / 167 / 0.010
  fg3dmot:   {mota_min: 0.41, hota_min: 0.36, idsw_max: 149, ate_rmse_max_m: 0.22}  # measured 0.4645 / 0.4136 / 112 / 0.010
  ab3dmot:   {mota_min: 0.26, hota_min: 0.24, idsw_max: 378, ate_rmse_max_m: 0.22}  # measured 0.3110 / 0.2956 / 288 / 0.012
  separate:  {mota_min: 0.55, hota_min: 0.36, idsw_max: 218, ate_rmse_max_m: 0.22}  # measured 0.6043 / 0.4163 / 165 / 0.011
  classes:
    car:
      conf:      {mota_min: -0.20, hota_min: 0.45, idsw_max: 3}  # measured -0.1449 / 0.5090 / 0
      conf-pred: {mota_min: -1.38, hota_min: 0.35, idsw_max: 5}  # measured -1.3227 / 0.4015 / 1
      fg3dmot:   {mota_min: -0.52, hota_min: 0.42, idsw_max: 3}  # measured -0.4676 / 0.4715 / 0
      ab3dmot:   {mota_min: -0.83, hota_min: 0.31, idsw_max: 18}  # measured -0.7749 / 0.3633 / 11
      separate:  {mota_min: -0.20, hota_min: 0.45, idsw_max: 3}  # measured -0.1471 / 0.5086 / 0
    pedestrian:
      conf:      {mota_min: 0.69, hota_min: 0.31, idsw_max: 204}  # measured 0.7409 / 0.3609 / 154
      conf-pred: {mota_min: 0.48, hota_min: 0.28, idsw_max: 215}  # measured 0.5352 / 0.3321 / 163
      fg3dmot:   {mota_min: 0.60, hota_min: 0.31, idsw_max: 143}  # measured 0.6521 / 0.3636 / 107
      ab3dmot:   {mota_min: 0.47, hota_min: 0.18, idsw_max: 341}  # measured 0.5296 / 0.2392 / 260
      separate:  {mota_min: 0.68, hota_min: 0.29, idsw_max: 214}  # measured 0.7392 / 0.3449 / 162
    cyclist:
      conf:      {mota_min: 0.54, hota_min: 0.51, idsw_max: 7}  # measured 0.5989 / 0.5633 / 3
      conf-pred: {mota_min: 0.05, hota_min: 0.42, idsw_max: 7}  # measured 0.1048 / 0.4776 / 3
      fg3dmot:   {mota_min: 0.26, hota_min: 0.44, idsw_max: 10}  # measured 0.3162 / 0.4998 / 5
      ab3dmot:   {mota_min: 0.08, hota_min: 0.33, idsw_max: 26}  # measured 0.1382 / 0.3819 / 17
      separate:  {mota_min: 0.54, hota_min: 0.51, idsw_max: 7}  # measured 0.5989 / 0.5633 / 3
# END expected
