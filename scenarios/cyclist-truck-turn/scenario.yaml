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
# Regression figures of the first 250 frames, measured 2026-12-17 with
# `slammot run cyclist-truck-turn --method all --frames 250` (seed 43) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 250
  conf:      {mota_min: 0.78, hota_min: 0.56, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured 0.8339 / 0.6162 / 3 / 0.027
  conf-pred: {mota_min: 0.79, hota_min: 0.56, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured 0.8441 / 0.6142 / 3 / 0.023
  fg3dmot:   {mota_min: 0.77, hota_min: 0.53, idsw_max: 16, ate_rmse_max_m: 0.25}  # measured 0.8220 / 0.5885 / 10 / 0.034
  ab3dmot:   {mota_min: 0.49, hota_min: 0.36, idsw_max: 41, ate_rmse_max_m: 0.24}  # measured 0.5415 / 0.4103 / 29 / 0.028
  separate:  {mota_min: 0.78, hota_min: 0.56, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured 0.8339 / 0.6155 / 3 / 0.029
  classes:
    car:
      conf:      {mota_min: 0.79, hota_min: 0.69, idsw_max: 3}  # measured 0.8433 / 0.7466 / 0
      conf-pred: {mota_min: 0.79, hota_min: 0.69, idsw_max: 3}  # measured 0.8433 / 0.7413 / 0
      fg3dmot:   {mota_min: 0.80, hota_min: 0.68, idsw_max: 6}  # measured 0.8557 / 0.7381 / 2
      ab3dmot:   {mota_min: 0.43, hota_min: 0.41, idsw_max: 15}  # measured 0.4804 / 0.4679 / 9
      separate:  {mota_min: 0.79, hota_min: 0.69, idsw_max: 3}  # measured 0.8433 / 0.7452 / 0
    pedestrian:
      conf:      {mota_min: 0.63, hota_min: 0.35, idsw_max: 3}  # measured 0.6858 / 0.4024 / 0
      conf-pred: {mota_min: 0.66, hota_min: 0.35, idsw_max: 3}  # measured 0.7124 / 0.4045 / 0
      fg3dmot:   {mota_min: 0.61, hota_min: 0.29, idsw_max: 6}  # measured 0.6637 / 0.3475 / 2
      ab3dmot:   {mota_min: 0.20, hota_min: 0.13, idsw_max: 13}  # measured 0.2566 / 0.1845 / 7
      separate:  {mota_min: 0.63, hota_min: 0.35, idsw_max: 3}  # measured 0.6858 / 0.4019 / 0
    cyclist:
      conf:      {mota_min: 0.84, hota_min: 0.48, idsw_max: 7}  # measured 0.8955 / 0.5329 / 3
      conf-pred: {mota_min: 0.85, hota_min: 0.48, idsw_max: 7}  # measured 0.9083 / 0.5310 / 3
      fg3dmot:   {mota_min: 0.81, hota_min: 0.43, idsw_max: 11}  # measured 0.8635 / 0.4832 / 6
      ab3dmot:   {mota_min: 0.69, hota_min: 0.37, idsw_max: 20}  # measured 0.7420 / 0.4211 / 13
      separate:  {mota_min: 0.84, hota_min: 0.48, idsw_max: 7}  # measured 0.8955 / 0.5330 / 3
# END expected
