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
# Regression figures of the first 250 frames, measured 2026-12-17 with
# `slammot run cyclist-truck-turn --method all --frames 250` (seed 43) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 250
  conf:      {mota_min: -0.48, hota_min: 0.38, idsw_max: 9, ate_rmse_max_m: 5.64}  # measured -0.4288 / 0.4345 / 4 / 4.185
  conf-pred: {mota_min: -1.71, hota_min: 0.29, idsw_max: 7, ate_rmse_max_m: 4.02}  # measured -1.6585 / 0.3497 / 3 / 2.937
  fg3dmot:   {mota_min: -0.34, hota_min: 0.36, idsw_max: 13, ate_rmse_max_m: 0.98}  # measured -0.2873 / 0.4105 / 7 / 0.596
  ab3dmot:   {mota_min: -1.01, hota_min: 0.25, idsw_max: 29, ate_rmse_max_m: 0.23}  # measured -0.9585 / 0.3091 / 20 / 0.022
  separate:  {mota_min: -0.48, hota_min: 0.38, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -0.4212 / 0.4354 / 4 / 0.025
  classes:
    car:
      conf:      {mota_min: -1.03, hota_min: 0.41, idsw_max: 5}  # measured -0.9711 / 0.4669 / 1
      conf-pred: {mota_min: -2.54, hota_min: 0.32, idsw_max: 5}  # measured -2.4845 / 0.3755 / 1
      fg3dmot:   {mota_min: -0.42, hota_min: 0.42, idsw_max: 6}  # measured -0.3649 / 0.4730 / 2
      ab3dmot:   {mota_min: -1.63, hota_min: 0.29, idsw_max: 7}  # measured -1.5794 / 0.3445 / 3
      separate:  {mota_min: -1.00, hota_min: 0.41, idsw_max: 5}  # measured -0.9402 / 0.4694 / 1
    pedestrian:
      conf:      {mota_min: -1.38, hota_min: 0.23, idsw_max: 5}  # measured -1.3230 / 0.2876 / 1
      conf-pred: {mota_min: -3.80, hota_min: 0.16, idsw_max: 3}  # measured -3.7478 / 0.2155 / 0
      fg3dmot:   {mota_min: -1.86, hota_min: 0.18, idsw_max: 5}  # measured -1.8053 / 0.2321 / 1
      ab3dmot:   {mota_min: -2.44, hota_min: 0.07, idsw_max: 13}  # measured -2.3805 / 0.1269 / 7
      separate:  {mota_min: -1.40, hota_min: 0.23, idsw_max: 5}  # measured -1.3496 / 0.2870 / 1
    cyclist:
      conf:      {mota_min: 0.51, hota_min: 0.42, idsw_max: 6}  # measured 0.5629 / 0.4750 / 2
      conf-pred: {mota_min: 0.15, hota_min: 0.37, idsw_max: 6}  # measured 0.2026 / 0.4202 / 2
      fg3dmot:   {mota_min: 0.47, hota_min: 0.40, idsw_max: 9}  # measured 0.5245 / 0.4506 / 4
      ab3dmot:   {mota_min: 0.31, hota_min: 0.32, idsw_max: 16}  # measured 0.3689 / 0.3703 / 10
      separate:  {mota_min: 0.51, hota_min: 0.42, idsw_max: 6}  # measured 0.5629 / 0.4752 / 2
# END expected
