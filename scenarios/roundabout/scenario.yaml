# Roundabout with a built-up central island: the ego comes in from the south, goes three quarters
# round (curved motion at a steady yaw rate, where CTRV matters) and leaves west. Circulating
# traffic disappears behind the island and reappears; corner blocks hide the arms from each other.
name: roundabout
description: Ego enters from the south, goes 3/4 round a built-up island and exits west; traffic from every arm.
sumo:
  net: roundabout.net.xml
  routes: roundabout.rou.xml
ego: ego
duration_s: 40
seed: 41
sensor: hdl64e
scene:
  buildings:
    polygons: {file: roundabout.poly.xml, type: building}
detector: {profile: pointrcnn}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 150 frames, measured 2026-12-13 with
# `slammot run roundabout --method all --frames 150` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 150
  conf:      {mota_min: 0.69, hota_min: 0.35, idsw_max: 35, ate_rmse_max_m: 0.67}  # measured 0.7466 / 0.4071 / 24 / 0.357
  conf-pred: {mota_min: 0.75, hota_min: 0.45, idsw_max: 36, ate_rmse_max_m: 0.57}  # measured 0.8012 / 0.5044 / 25 / 0.277
  fg3dmot:   {mota_min: 0.74, hota_min: 0.39, idsw_max: 40, ate_rmse_max_m: 0.75}  # measured 0.7936 / 0.4473 / 28 / 0.419
  ab3dmot:   {mota_min: 0.66, hota_min: 0.37, idsw_max: 32, ate_rmse_max_m: 0.65}  # measured 0.7178 / 0.4294 / 22 / 0.344
  separate:  {mota_min: 0.70, hota_min: 0.39, idsw_max: 24, ate_rmse_max_m: 0.33}  # measured 0.7587 / 0.4401 / 16 / 0.100
# END expected
