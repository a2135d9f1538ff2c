# Default scenario: signalised four-way junction. The ego comes from the south behind a queued
# car, waits on red, then turns right; a bus parked at the south-east corner hides the cross
# traffic passing behind it for a second or two at a time.
name: intersection-occlusion
description: Ego waits on red then turns right; cross traffic passes behind a bus parked at the corner.
sumo:
  net: intersection.net.xml
  routes: intersection.rou.xml
  additional: [intersection.tls.xml]
ego: ego
duration_s: 45
seed: 11
sensor: hdl64e
scene:
  buildings:
    from_blocks: {setback_m: 9, min_height_m: 8, max_height_m: 22, lot_length_m: 16}
  street_furniture: {pole_spacing_m: 18}
  parked:
    - {name: corner_bus, class: bus, position: [8.9, -18.0], size: [12.0, 2.5, 3.2], yaw_deg: 90}
detector: {profile: pvrcnn}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 200 frames, measured 2026-12-13 with
# `slammot run intersection-occlusion --method all --frames 200` (seed 11) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 200
  conf:      {mota_min: 0.85, hota_min: 0.57, idsw_max: 19, ate_rmse_max_m: 52.13}  # measured 0.9073 / 0.6228 / 12 / 39.942
  conf-pred: {mota_min: 0.82, hota_min: 0.58, idsw_max: 33, ate_rmse_max_m: 53.73}  # measured 0.8764 / 0.6356 / 23 / 41.169
  fg3dmot:   {mota_min: 0.81, hota_min: 0.53, idsw_max: 36, ate_rmse_max_m: 53.73}  # measured 0.8642 / 0.5844 / 25 / 41.170
  ab3dmot:   {mota_min: 0.78, hota_min: 0.53, idsw_max: 23, ate_rmse_max_m: 55.17}  # measured 0.8300 / 0.5804 / 15 / 42.283
  separate:  {mota_min: 0.84, hota_min: 0.56, idsw_max: 20, ate_rmse_max_m: 53.74}  # measured 0.8985 / 0.6177 / 13 / 41.184
# END expected
