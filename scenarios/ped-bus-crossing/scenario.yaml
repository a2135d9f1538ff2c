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
# train-minus-val: car 1.38, pedestrian 0.75, cyclist 0.31; docs/detector-false-positives.md).
detector:
  profile: pointrcnn
  fp_rate_per_frame: 1.38
  pedestrian_profile: {base: pointrcnn-pedestrian, fp_rate_per_frame: 0.75}
  cyclist_profile: {base: pointrcnn-cyclist, fp_rate_per_frame: 0.31}
  persistent_false_positives: {enabled: true}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 350 frames, measured 2026-12-17 with
# `slammot run ped-bus-crossing --method all --frames 350` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 350
  conf:      {mota_min: 0.83, hota_min: 0.51, idsw_max: 11, ate_rmse_max_m: 0.23}  # measured 0.8828 / 0.5677 / 6 / 0.022
  conf-pred: {mota_min: 0.85, hota_min: 0.52, idsw_max: 19, ate_rmse_max_m: 0.23}  # measured 0.9048 / 0.5758 / 12 / 0.023
  fg3dmot:   {mota_min: 0.82, hota_min: 0.43, idsw_max: 88, ate_rmse_max_m: 0.23}  # measured 0.8761 / 0.4863 / 65 / 0.020
  ab3dmot:   {mota_min: 0.68, hota_min: 0.28, idsw_max: 162, ate_rmse_max_m: 0.24}  # measured 0.7351 / 0.3329 / 122 / 0.024
  separate:  {mota_min: 0.83, hota_min: 0.51, idsw_max: 11, ate_rmse_max_m: 0.23}  # measured 0.8832 / 0.5676 / 6 / 0.023
  classes:
    car:
      conf:      {mota_min: 0.85, hota_min: 0.65, idsw_max: 5}  # measured 0.9048 / 0.7095 / 1
      conf-pred: {mota_min: 0.85, hota_min: 0.65, idsw_max: 5}  # measured 0.9085 / 0.7023 / 1
      fg3dmot:   {mota_min: 0.82, hota_min: 0.58, idsw_max: 36}  # measured 0.8707 / 0.6391 / 25
      ab3dmot:   {mota_min: 0.63, hota_min: 0.40, idsw_max: 52}  # measured 0.6895 / 0.4516 / 37
      separate:  {mota_min: 0.85, hota_min: 0.65, idsw_max: 5}  # measured 0.9048 / 0.7092 / 1
    pedestrian:
      conf:      {mota_min: 0.82, hota_min: 0.41, idsw_max: 10}  # measured 0.8709 / 0.4603 / 5
      conf-pred: {mota_min: 0.85, hota_min: 0.42, idsw_max: 18}  # measured 0.9028 / 0.4798 / 11
      fg3dmot:   {mota_min: 0.82, hota_min: 0.31, idsw_max: 55}  # measured 0.8790 / 0.3700 / 40
      ab3dmot:   {mota_min: 0.72, hota_min: 0.18, idsw_max: 114}  # measured 0.7734 / 0.2373 / 85
      separate:  {mota_min: 0.82, hota_min: 0.41, idsw_max: 10}  # measured 0.8716 / 0.4605 / 5
# END expected
