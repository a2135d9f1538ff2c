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
  conf:      {mota_min: 0.33, hota_min: 0.48, idsw_max: 6, ate_rmse_max_m: 1.06}  # measured 0.3898 / 0.5390 / 2 / 0.660
  conf-pred: {mota_min: 0.40, hota_min: 0.49, idsw_max: 6, ate_rmse_max_m: 0.64}  # measured 0.4593 / 0.5456 / 2 / 0.335
  fg3dmot:   {mota_min: 0.61, hota_min: 0.48, idsw_max: 11, ate_rmse_max_m: 3.67}  # measured 0.6602 / 0.5344 / 6 / 2.664
  ab3dmot:   {mota_min: -0.67, hota_min: 0.27, idsw_max: 29, ate_rmse_max_m: 0.24}  # measured -0.6153 / 0.3285 / 20 / 0.024
  separate:  {mota_min: 0.33, hota_min: 0.48, idsw_max: 6, ate_rmse_max_m: 0.24}  # measured 0.3839 / 0.5388 / 2 / 0.025
  classes:
    car:
      conf:      {mota_min: -0.18, hota_min: 0.51, idsw_max: 3}  # measured -0.1216 / 0.5616 / 0
      conf-pred: {mota_min: -0.01, hota_min: 0.52, idsw_max: 3}  # measured 0.0412 / 0.5788 / 0
      fg3dmot:   {mota_min: 0.45, hota_min: 0.53, idsw_max: 5}  # measured 0.5072 / 0.5893 / 1
      ab3dmot:   {mota_min: -1.83, hota_min: 0.28, idsw_max: 7}  # measured -1.7773 / 0.3348 / 3
      separate:  {mota_min: -0.19, hota_min: 0.51, idsw_max: 3}  # measured -0.1361 / 0.5606 / 0
    pedestrian:
      conf:      {mota_min: 0.52, hota_min: 0.37, idsw_max: 3}  # measured 0.5708 / 0.4273 / 0
      conf-pred: {mota_min: 0.53, hota_min: 0.37, idsw_max: 3}  # measured 0.5841 / 0.4257 / 0
      fg3dmot:   {mota_min: 0.58, hota_min: 0.33, idsw_max: 5}  # measured 0.6327 / 0.3841 / 1
      ab3dmot:   {mota_min: -0.75, hota_min: 0.10, idsw_max: 13}  # measured -0.6991 / 0.1516 / 7
      separate:  {mota_min: 0.52, hota_min: 0.37, idsw_max: 3}  # measured 0.5708 / 0.4284 / 0
    cyclist:
      conf:      {mota_min: 0.78, hota_min: 0.48, idsw_max: 6}  # measured 0.8316 / 0.5354 / 2
      conf-pred: {mota_min: 0.78, hota_min: 0.47, idsw_max: 6}  # measured 0.8316 / 0.5270 / 2
      fg3dmot:   {mota_min: 0.78, hota_min: 0.46, idsw_max: 9}  # measured 0.8316 / 0.5120 / 4
      ab3dmot:   {mota_min: 0.57, hota_min: 0.35, idsw_max: 16}  # measured 0.6269 / 0.4076 / 10
      separate:  {mota_min: 0.78, hota_min: 0.48, idsw_max: 6}  # measured 0.8316 / 0.5358 / 2
# END expected
