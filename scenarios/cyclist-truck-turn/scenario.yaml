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
  conf:      {mota_min: -0.21, hota_min: 0.41, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -0.1593 / 0.4659 / 3 / 0.025
  conf-pred: {mota_min: -1.49, hota_min: 0.31, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -1.4381 / 0.3644 / 3 / 0.025
  fg3dmot:   {mota_min: -0.79, hota_min: 0.35, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -0.7390 / 0.4028 / 4 / 0.023
  ab3dmot:   {mota_min: -1.18, hota_min: 0.25, idsw_max: 29, ate_rmse_max_m: 0.24}  # measured -1.1263 / 0.3018 / 20 / 0.028
  separate:  {mota_min: -0.21, hota_min: 0.41, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -0.1593 / 0.4658 / 3 / 0.027
  classes:
    car:
      conf:      {mota_min: -0.49, hota_min: 0.46, idsw_max: 5}  # measured -0.4330 / 0.5186 / 1
      conf-pred: {mota_min: -1.51, hota_min: 0.37, idsw_max: 5}  # measured -1.4577 / 0.4298 / 1
      fg3dmot:   {mota_min: -0.53, hota_min: 0.46, idsw_max: 3}  # measured -0.4742 / 0.5134 / 0
      ab3dmot:   {mota_min: -0.91, hota_min: 0.33, idsw_max: 7}  # measured -0.8598 / 0.3853 / 3
      separate:  {mota_min: -0.49, hota_min: 0.46, idsw_max: 5}  # measured -0.4330 / 0.5185 / 1
    pedestrian:
      conf:      {mota_min: -1.00, hota_min: 0.25, idsw_max: 3}  # measured -0.9469 / 0.3095 / 0
      conf-pred: {mota_min: -4.80, hota_min: 0.14, idsw_max: 3}  # measured -4.7478 / 0.1994 / 0
      fg3dmot:   {mota_min: -3.63, hota_min: 0.13, idsw_max: 5}  # measured -3.5796 / 0.1898 / 1
      ab3dmot:   {mota_min: -4.33, hota_min: 0.05, idsw_max: 13}  # measured -4.2743 / 0.1045 / 7
      separate:  {mota_min: -1.00, hota_min: 0.25, idsw_max: 3}  # measured -0.9469 / 0.3097 / 0
    cyclist:
      conf:      {mota_min: 0.45, hota_min: 0.42, idsw_max: 6}  # measured 0.5032 / 0.4768 / 2
      conf-pred: {mota_min: 0.12, hota_min: 0.37, idsw_max: 6}  # measured 0.1770 / 0.4281 / 2
      fg3dmot:   {mota_min: 0.30, hota_min: 0.39, idsw_max: 7}  # measured 0.3561 / 0.4451 / 3
      ab3dmot:   {mota_min: 0.06, hota_min: 0.30, idsw_max: 16}  # measured 0.1151 / 0.3510 / 10
      separate:  {mota_min: 0.45, hota_min: 0.42, idsw_max: 6}  # measured 0.5032 / 0.4763 / 2
# END expected
