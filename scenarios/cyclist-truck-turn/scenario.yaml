# VRU occlusion (issue 20): the ego follows a truck towards a green light in the next lane; the
# truck turns right across the bike lane and waits in the junction while a stream of cyclists
# rides straight on past its right side, hidden from the ego by the truck for seconds at a time.
# Pedestrians walk north on the sidewalk beyond the bike lane.
name: cyclist-truck-turn
description: A truck turning right hides the cyclists riding straight on its right; the ego passes it.
sumo:
  net: vru.net.xml
  routes: truck.rou.xml
ego: ego
duration_s: 28
seed: 43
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
# Regression figures of the first 250 frames, measured 2026-12-18 with
# `slammot run cyclist-truck-turn --method all --frames 250` (seed 43) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 250
  conf:      {mota_min: -0.53, hota_min: 0.38, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -0.4703 / 0.4324 / 3 / 0.025
  conf-pred: {mota_min: -2.02, hota_min: 0.28, idsw_max: 7, ate_rmse_max_m: 0.35}  # measured -1.9610 / 0.3370 / 3 / 0.108
  fg3dmot:   {mota_min: -1.11, hota_min: 0.33, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -1.0508 / 0.3813 / 4 / 0.023
  ab3dmot:   {mota_min: -1.74, hota_min: 0.22, idsw_max: 28, ate_rmse_max_m: 0.24}  # measured -1.6814 / 0.2786 / 19 / 0.027
  separate:  {mota_min: -0.53, hota_min: 0.38, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -0.4703 / 0.4318 / 3 / 0.028
  classes:
    car:
      conf:      {mota_min: -0.80, hota_min: 0.43, idsw_max: 5}  # measured -0.7402 / 0.4841 / 1
      conf-pred: {mota_min: -2.14, hota_min: 0.34, idsw_max: 5}  # measured -2.0887 / 0.3916 / 1
      fg3dmot:   {mota_min: -1.09, hota_min: 0.41, idsw_max: 3}  # measured -1.0351 / 0.4631 / 0
      ab3dmot:   {mota_min: -1.80, hota_min: 0.28, idsw_max: 6}  # measured -1.7485 / 0.3385 / 2
      separate:  {mota_min: -0.80, hota_min: 0.43, idsw_max: 5}  # measured -0.7402 / 0.4832 / 1
    pedestrian:
      conf:      {mota_min: -1.68, hota_min: 0.22, idsw_max: 3}  # measured -1.6283 / 0.2769 / 0
      conf-pred: {mota_min: -5.35, hota_min: 0.14, idsw_max: 3}  # measured -5.2920 / 0.1915 / 0
      fg3dmot:   {mota_min: -3.53, hota_min: 0.14, idsw_max: 5}  # measured -3.4735 / 0.1916 / 1
      ab3dmot:   {mota_min: -4.71, hota_min: 0.05, idsw_max: 13}  # measured -4.6549 / 0.1013 / 7
      separate:  {mota_min: -1.68, hota_min: 0.22, idsw_max: 3}  # measured -1.6283 / 0.2769 / 0
    cyclist:
      conf:      {mota_min: 0.31, hota_min: 0.40, idsw_max: 6}  # measured 0.3667 / 0.4550 / 2
      conf-pred: {mota_min: -0.28, hota_min: 0.33, idsw_max: 6}  # measured -0.2239 / 0.3847 / 2
      fg3dmot:   {mota_min: 0.05, hota_min: 0.36, idsw_max: 7}  # measured 0.1002 / 0.4122 / 3
      ab3dmot:   {mota_min: -0.23, hota_min: 0.27, idsw_max: 16}  # measured -0.1791 / 0.3245 / 10
      separate:  {mota_min: 0.31, hota_min: 0.40, idsw_max: 6}  # measured 0.3667 / 0.4548 / 2
# END expected
