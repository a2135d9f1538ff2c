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
  conf:      {mota_min: -0.16, hota_min: 0.41, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -0.1076 / 0.4673 / 4 / 0.023
  conf-pred: {mota_min: -1.30, hota_min: 0.32, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -1.2415 / 0.3725 / 3 / 0.026
  fg3dmot:   {mota_min: -0.24, hota_min: 0.39, idsw_max: 10, ate_rmse_max_m: 0.24}  # measured -0.1805 / 0.4496 / 5 / 0.024
  ab3dmot:   {mota_min: -0.66, hota_min: 0.28, idsw_max: 28, ate_rmse_max_m: 0.24}  # measured -0.6034 / 0.3320 / 19 / 0.026
  separate:  {mota_min: -0.16, hota_min: 0.41, idsw_max: 9, ate_rmse_max_m: 0.24}  # measured -0.1076 / 0.4675 / 4 / 0.026
  classes:
    car:
      conf:      {mota_min: -0.58, hota_min: 0.45, idsw_max: 6}  # measured -0.5216 / 0.5059 / 2
      conf-pred: {mota_min: -2.09, hota_min: 0.34, idsw_max: 5}  # measured -2.0330 / 0.3964 / 1
      fg3dmot:   {mota_min: -0.27, hota_min: 0.49, idsw_max: 3}  # measured -0.2165 / 0.5456 / 0
      ab3dmot:   {mota_min: -0.95, hota_min: 0.33, idsw_max: 6}  # measured -0.8928 / 0.3864 / 2
      separate:  {mota_min: -0.58, hota_min: 0.45, idsw_max: 6}  # measured -0.5216 / 0.5063 / 2
    pedestrian:
      conf:      {mota_min: -0.79, hota_min: 0.27, idsw_max: 3}  # measured -0.7389 / 0.3216 / 0
      conf-pred: {mota_min: -3.04, hota_min: 0.18, idsw_max: 3}  # measured -2.9867 / 0.2323 / 0
      fg3dmot:   {mota_min: -1.67, hota_min: 0.18, idsw_max: 5}  # measured -1.6106 / 0.2387 / 1
      ab3dmot:   {mota_min: -2.17, hota_min: 0.08, idsw_max: 13}  # measured -2.1150 / 0.1314 / 7
      separate:  {mota_min: -0.79, hota_min: 0.27, idsw_max: 3}  # measured -0.7389 / 0.3217 / 0
    cyclist:
      conf:      {mota_min: 0.57, hota_min: 0.43, idsw_max: 6}  # measured 0.6247 / 0.4864 / 2
      conf-pred: {mota_min: 0.36, hota_min: 0.39, idsw_max: 6}  # measured 0.4179 / 0.4493 / 2
      fg3dmot:   {mota_min: 0.49, hota_min: 0.40, idsw_max: 9}  # measured 0.5458 / 0.4548 / 4
      ab3dmot:   {mota_min: 0.37, hota_min: 0.32, idsw_max: 16}  # measured 0.4243 / 0.3775 / 10
      separate:  {mota_min: 0.57, hota_min: 0.43, idsw_max: 6}  # measured 0.6247 / 0.4863 / 2
# END expected
