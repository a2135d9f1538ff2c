# VRU occlusion (issue 20): pedestrians walk along the sidewalk behind a bus stopped short of a
# signalised junction and cross in front of it, while the ego waits on red in the lane beside the
# bus; others cross towards the bus and walk on behind it. North-south traffic passes in front.
name: ped-bus-crossing
description: Ego waits on red beside a stopped bus; pedestrians walk behind the bus and cross in front of it.
sumo:
  net: vru.net.xml
  routes: bus.rou.xml
ego: ego
duration_s: 40
seed: 41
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
# `slammot run ped-bus-crossing --method all --frames 350` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.44, hota_min: 0.46, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.4953 / 0.5161 / 5 / 0.021
  conf-pred: {mota_min: 0.03, hota_min: 0.40, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.0810 / 0.4523 / 5 / 0.020
  fg3dmot:   {mota_min: 0.42, hota_min: 0.41, idsw_max: 35, ate_rmse_max_m: 0.23}  # measured 0.4751 / 0.4683 / 24 / 0.020
  ab3dmot:   {mota_min: 0.25, hota_min: 0.22, idsw_max: 123, ate_rmse_max_m: 0.23}  # measured 0.3011 / 0.2738 / 92 / 0.021
  separate:  {mota_min: 0.44, hota_min: 0.46, idsw_max: 10, ate_rmse_max_m: 0.23}  # measured 0.4934 / 0.5159 / 5 / 0.020
  classes:
    car:
      conf:      {mota_min: 0.01, hota_min: 0.40, idsw_max: 5}  # measured 0.0698 / 0.4529 / 1
      conf-pred: {mota_min: -0.63, hota_min: 0.33, idsw_max: 5}  # measured -0.5796 / 0.3804 / 1
      fg3dmot:   {mota_min: 0.10, hota_min: 0.41, idsw_max: 5}  # measured 0.1599 / 0.4659 / 1
      ab3dmot:   {mota_min: -0.12, hota_min: 0.25, idsw_max: 16}  # measured -0.0623 / 0.3066 / 10
      separate:  {mota_min: 0.01, hota_min: 0.40, idsw_max: 5}  # measured 0.0642 / 0.4523 / 1
    pedestrian:
      conf:      {mota_min: 0.72, hota_min: 0.49, idsw_max: 9}  # measured 0.7743 / 0.5465 / 4
      conf-pred: {mota_min: 0.46, hota_min: 0.44, idsw_max: 9}  # measured 0.5143 / 0.4947 / 4
      fg3dmot:   {mota_min: 0.64, hota_min: 0.41, idsw_max: 33}  # measured 0.6966 / 0.4627 / 23
      ab3dmot:   {mota_min: 0.51, hota_min: 0.19, idsw_max: 110}  # measured 0.5631 / 0.2494 / 82
      separate:  {mota_min: 0.72, hota_min: 0.49, idsw_max: 9}  # measured 0.7743 / 0.5467 / 4
# END expected
