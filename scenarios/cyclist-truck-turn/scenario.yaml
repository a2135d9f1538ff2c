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
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md).
detector: {profile: pointrcnn, pedestrian_profile: pointrcnn-pedestrian, cyclist_profile: pointrcnn-cyclist}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 250 frames, measured 2026-12-17 with
# `slammot run cyclist-truck-turn --method all --frames 250` (seed 43) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 250
  conf:      {mota_min: 0.80, hota_min: 0.56, idsw_max: 7, ate_rmse_max_m: 0.30}  # measured 0.8508 / 0.6125 / 3 / 0.071
  conf-pred: {mota_min: 0.83, hota_min: 0.57, idsw_max: 7, ate_rmse_max_m: 0.34}  # measured 0.8890 / 0.6254 / 3 / 0.106
  fg3dmot:   {mota_min: 0.82, hota_min: 0.56, idsw_max: 14, ate_rmse_max_m: 0.33}  # measured 0.8797 / 0.6184 / 8 / 0.094
  ab3dmot:   {mota_min: 0.66, hota_min: 0.38, idsw_max: 41, ate_rmse_max_m: 0.24}  # measured 0.7127 / 0.4387 / 29 / 0.024
  separate:  {mota_min: 0.80, hota_min: 0.56, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured 0.8508 / 0.6127 / 3 / 0.024
  classes:
    car:
      conf:      {mota_min: 0.90, hota_min: 0.73, idsw_max: 3}  # measured 0.9567 / 0.7863 / 0
      conf-pred: {mota_min: 0.90, hota_min: 0.73, idsw_max: 3}  # measured 0.9567 / 0.7804 / 0
      fg3dmot:   {mota_min: 0.90, hota_min: 0.72, idsw_max: 6}  # measured 0.9546 / 0.7720 / 2
      ab3dmot:   {mota_min: 0.71, hota_min: 0.46, idsw_max: 15}  # measured 0.7629 / 0.5183 / 9
      separate:  {mota_min: 0.90, hota_min: 0.73, idsw_max: 3}  # measured 0.9567 / 0.7860 / 0
    pedestrian:
      conf:      {mota_min: 0.54, hota_min: 0.30, idsw_max: 3}  # measured 0.5973 / 0.3567 / 0
      conf-pred: {mota_min: 0.65, hota_min: 0.34, idsw_max: 3}  # measured 0.7035 / 0.3987 / 0
      fg3dmot:   {mota_min: 0.64, hota_min: 0.33, idsw_max: 6}  # measured 0.6903 / 0.3804 / 2
      ab3dmot:   {mota_min: 0.36, hota_min: 0.14, idsw_max: 13}  # measured 0.4159 / 0.1968 / 7
      separate:  {mota_min: 0.54, hota_min: 0.30, idsw_max: 3}  # measured 0.5973 / 0.3569 / 0
    cyclist:
      conf:      {mota_min: 0.81, hota_min: 0.45, idsw_max: 7}  # measured 0.8635 / 0.5088 / 3
      conf-pred: {mota_min: 0.85, hota_min: 0.47, idsw_max: 7}  # measured 0.9083 / 0.5295 / 3
      fg3dmot:   {mota_min: 0.84, hota_min: 0.47, idsw_max: 9}  # measured 0.8934 / 0.5276 / 4
      ab3dmot:   {mota_min: 0.75, hota_min: 0.38, idsw_max: 20}  # measured 0.8038 / 0.4334 / 13
      separate:  {mota_min: 0.81, hota_min: 0.45, idsw_max: 7}  # measured 0.8635 / 0.5095 / 3
# END expected
