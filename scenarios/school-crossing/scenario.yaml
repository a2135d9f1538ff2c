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
  conf:      {mota_min: 0.61, hota_min: 0.35, idsw_max: 209, ate_rmse_max_m: 0.21}  # measured 0.6628 / 0.4034 / 158 / 0.006
  conf-pred: {mota_min: 0.34, hota_min: 0.33, idsw_max: 188, ate_rmse_max_m: 0.21}  # measured 0.3998 / 0.3801 / 142 / 0.007
  fg3dmot:   {mota_min: 0.62, hota_min: 0.38, idsw_max: 133, ate_rmse_max_m: 0.21}  # measured 0.6778 / 0.4357 / 100 / 0.007
  ab3dmot:   {mota_min: 0.48, hota_min: 0.25, idsw_max: 335, ate_rmse_max_m: 0.22}  # measured 0.5386 / 0.3047 / 255 / 0.009
  separate:  {mota_min: 0.61, hota_min: 0.36, idsw_max: 205, ate_rmse_max_m: 0.21}  # measured 0.6601 / 0.4117 / 155 / 0.006
  classes:
    car:
      conf:      {mota_min: 0.02, hota_min: 0.49, idsw_max: 3}  # measured 0.0794 / 0.5416 / 0
      conf-pred: {mota_min: -1.09, hota_min: 0.37, idsw_max: 3}  # measured -1.0393 / 0.4217 / 0
      fg3dmot:   {mota_min: 0.13, hota_min: 0.50, idsw_max: 3}  # measured 0.1894 / 0.5599 / 0
      ab3dmot:   {mota_min: -0.24, hota_min: 0.34, idsw_max: 24}  # measured -0.1814 / 0.3953 / 16
      separate:  {mota_min: 0.02, hota_min: 0.49, idsw_max: 3}  # measured 0.0794 / 0.5419 / 0
    pedestrian:
      conf:      {mota_min: 0.73, hota_min: 0.30, idsw_max: 209}  # measured 0.7819 / 0.3523 / 158
      conf-pred: {mota_min: 0.62, hota_min: 0.30, idsw_max: 188}  # measured 0.6781 / 0.3545 / 142
      fg3dmot:   {mota_min: 0.73, hota_min: 0.34, idsw_max: 133}  # measured 0.7808 / 0.3924 / 100
      ab3dmot:   {mota_min: 0.63, hota_min: 0.21, idsw_max: 314}  # measured 0.6887 / 0.2688 / 239
      separate:  {mota_min: 0.72, hota_min: 0.31, idsw_max: 205}  # measured 0.7787 / 0.3634 / 155
# END expected
