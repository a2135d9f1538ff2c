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
  conf:      {mota_min: 0.54, hota_min: 0.37, idsw_max: 210, ate_rmse_max_m: 0.22}  # measured 0.5968 / 0.4263 / 159 / 0.011
  conf-pred: {mota_min: 0.16, hota_min: 0.33, idsw_max: 195, ate_rmse_max_m: 0.22}  # measured 0.2140 / 0.3838 / 147 / 0.012
  fg3dmot:   {mota_min: 0.44, hota_min: 0.38, idsw_max: 158, ate_rmse_max_m: 0.22}  # measured 0.4993 / 0.4307 / 119 / 0.010
  ab3dmot:   {mota_min: 0.20, hota_min: 0.24, idsw_max: 379, ate_rmse_max_m: 0.22}  # measured 0.2596 / 0.2939 / 289 / 0.012
  separate:  {mota_min: 0.54, hota_min: 0.37, idsw_max: 210, ate_rmse_max_m: 0.22}  # measured 0.5954 / 0.4261 / 159 / 0.010
  classes:
    car:
      conf:      {mota_min: -0.30, hota_min: 0.45, idsw_max: 3}  # measured -0.2462 / 0.5054 / 0
      conf-pred: {mota_min: -1.57, hota_min: 0.34, idsw_max: 5}  # measured -1.5164 / 0.3974 / 1
      fg3dmot:   {mota_min: -0.54, hota_min: 0.42, idsw_max: 3}  # measured -0.4822 / 0.4790 / 0
      ab3dmot:   {mota_min: -1.10, hota_min: 0.30, idsw_max: 18}  # measured -1.0437 / 0.3502 / 11
      separate:  {mota_min: -0.31, hota_min: 0.45, idsw_max: 3}  # measured -0.2578 / 0.5041 / 0
    pedestrian:
      conf:      {mota_min: 0.68, hota_min: 0.30, idsw_max: 206}  # measured 0.7370 / 0.3576 / 156
      conf-pred: {mota_min: 0.46, hota_min: 0.29, idsw_max: 189}  # measured 0.5159 / 0.3408 / 143
      fg3dmot:   {mota_min: 0.63, hota_min: 0.33, idsw_max: 152}  # measured 0.6816 / 0.3825 / 114
      ab3dmot:   {mota_min: 0.47, hota_min: 0.19, idsw_max: 343}  # measured 0.5287 / 0.2419 / 261
      separate:  {mota_min: 0.68, hota_min: 0.30, idsw_max: 206}  # measured 0.7372 / 0.3575 / 156
    cyclist:
      conf:      {mota_min: 0.61, hota_min: 0.54, idsw_max: 7}  # measured 0.6676 / 0.5913 / 3
      conf-pred: {mota_min: 0.21, hota_min: 0.46, idsw_max: 7}  # measured 0.2611 / 0.5106 / 3
      fg3dmot:   {mota_min: 0.39, hota_min: 0.48, idsw_max: 10}  # measured 0.4490 / 0.5351 / 5
      ab3dmot:   {mota_min: -0.05, hota_min: 0.32, idsw_max: 26}  # measured 0.0054 / 0.3738 / 17
      separate:  {mota_min: 0.61, hota_min: 0.54, idsw_max: 7}  # measured 0.6676 / 0.5916 / 3
# END expected
