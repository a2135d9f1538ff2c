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
  conf:      {mota_min: -0.58, hota_min: 0.39, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured -0.5263 / 0.4439 / 5 / 0.022
  conf-pred: {mota_min: -2.01, hota_min: 0.30, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -1.9551 / 0.3536 / 3 / 0.027
  fg3dmot:   {mota_min: -1.02, hota_min: 0.35, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -0.9686 / 0.4030 / 4 / 0.024
  ab3dmot:   {mota_min: -2.29, hota_min: 0.21, idsw_max: 28, ate_rmse_max_m: 0.24}  # measured -2.2390 / 0.2683 / 19 / 0.025
  separate:  {mota_min: -0.58, hota_min: 0.39, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -0.5229 / 0.4434 / 4 / 0.028
  classes:
    car:
      conf:      {mota_min: -0.98, hota_min: 0.43, idsw_max: 7}  # measured -0.9258 / 0.4827 / 3
      conf-pred: {mota_min: -2.37, hota_min: 0.34, idsw_max: 5}  # measured -2.3113 / 0.3982 / 1
      fg3dmot:   {mota_min: -1.09, hota_min: 0.42, idsw_max: 3}  # measured -1.0392 / 0.4785 / 0
      ab3dmot:   {mota_min: -2.34, hota_min: 0.27, idsw_max: 6}  # measured -2.2804 / 0.3285 / 2
      separate:  {mota_min: -0.97, hota_min: 0.43, idsw_max: 6}  # measured -0.9175 / 0.4823 / 2
    pedestrian:
      conf:      {mota_min: -1.93, hota_min: 0.22, idsw_max: 3}  # measured -1.8717 / 0.2787 / 0
      conf-pred: {mota_min: -5.75, hota_min: 0.14, idsw_max: 3}  # measured -5.6947 / 0.1943 / 0
      fg3dmot:   {mota_min: -3.60, hota_min: 0.15, idsw_max: 5}  # measured -3.5442 / 0.2021 / 1
      ab3dmot:   {mota_min: -6.00, hota_min: 0.04, idsw_max: 13}  # measured -5.9425 / 0.0997 / 7
      separate:  {mota_min: -1.93, hota_min: 0.22, idsw_max: 3}  # measured -1.8717 / 0.2785 / 0
    cyclist:
      conf:      {mota_min: 0.48, hota_min: 0.45, idsw_max: 6}  # measured 0.5352 / 0.5052 / 2
      conf-pred: {mota_min: 0.16, hota_min: 0.40, idsw_max: 6}  # measured 0.2154 / 0.4550 / 2
      fg3dmot:   {mota_min: 0.29, hota_min: 0.41, idsw_max: 7}  # measured 0.3454 / 0.4662 / 3
      ab3dmot:   {mota_min: -0.47, hota_min: 0.26, idsw_max: 16}  # measured -0.4115 / 0.3145 / 10
      separate:  {mota_min: 0.48, hota_min: 0.45, idsw_max: 6}  # measured 0.5352 / 0.5053 / 2
# END expected
