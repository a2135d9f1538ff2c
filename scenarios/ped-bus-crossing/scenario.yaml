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
  conf:      {mota_min: 0.85, hota_min: 0.54, idsw_max: 9, ate_rmse_max_m: 0.23}  # measured 0.9092 / 0.5955 / 4 / 0.020
  conf-pred: {mota_min: 0.86, hota_min: 0.54, idsw_max: 9, ate_rmse_max_m: 0.23}  # measured 0.9148 / 0.5977 / 4 / 0.022
  fg3dmot:   {mota_min: 0.82, hota_min: 0.44, idsw_max: 81, ate_rmse_max_m: 0.23}  # measured 0.8752 / 0.4951 / 60 / 0.022
  ab3dmot:   {mota_min: 0.68, hota_min: 0.28, idsw_max: 162, ate_rmse_max_m: 0.24}  # measured 0.7351 / 0.3329 / 122 / 0.024
  separate:  {mota_min: 0.85, hota_min: 0.54, idsw_max: 9, ate_rmse_max_m: 0.23}  # measured 0.9092 / 0.5953 / 4 / 0.022
  classes:
    car:
      conf:      {mota_min: 0.85, hota_min: 0.65, idsw_max: 5}  # measured 0.9048 / 0.7096 / 1
      conf-pred: {mota_min: 0.85, hota_min: 0.65, idsw_max: 5}  # measured 0.9085 / 0.7022 / 1
      fg3dmot:   {mota_min: 0.82, hota_min: 0.58, idsw_max: 36}  # measured 0.8707 / 0.6391 / 25
      ab3dmot:   {mota_min: 0.63, hota_min: 0.40, idsw_max: 52}  # measured 0.6895 / 0.4516 / 37
      separate:  {mota_min: 0.85, hota_min: 0.65, idsw_max: 5}  # measured 0.9048 / 0.7091 / 1
    pedestrian:
      conf:      {mota_min: 0.86, hota_min: 0.45, idsw_max: 7}  # measured 0.9116 / 0.5072 / 3
      conf-pred: {mota_min: 0.86, hota_min: 0.46, idsw_max: 7}  # measured 0.9183 / 0.5156 / 3
      fg3dmot:   {mota_min: 0.82, hota_min: 0.33, idsw_max: 49}  # measured 0.8776 / 0.3852 / 35
      ab3dmot:   {mota_min: 0.72, hota_min: 0.18, idsw_max: 114}  # measured 0.7734 / 0.2373 / 85
      separate:  {mota_min: 0.86, hota_min: 0.45, idsw_max: 7}  # measured 0.9116 / 0.5072 / 3
# END expected
