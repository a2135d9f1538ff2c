# Dense city grid: 3 x 3 blocks of buildings between signalised junctions and 100+ vehicles (100
# inside the grid at t = 0, a stream from the fringe after). The ego comes in from the west, waits
# at the lights and turns left at the second junction; the buildings hide every cross street until
# the junction, and queues at the lights hide the cars behind them.
name: dense-grid
description: 3x3 block grid with buildings and 100+ vehicles; the ego crosses it, waiting at the lights, turning left.
sumo:
  net: dense.net.xml
  routes: dense.rou.xml
ego: ego
duration_s: 40
seed: 51
sensor: hdl64e
scene:
  buildings:
    from_blocks: {setback_m: 5, min_height_m: 10, max_height_m: 28, lot_length_m: 16}
  street_furniture: {pole_spacing_m: 18}
detector: {profile: pvrcnn}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 220 frames, measured 2026-12-13 with
# `slammot run dense-grid --method all --frames 220` (seed 51) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 220
  conf:      {mota_min: 0.80, hota_min: 0.51, idsw_max: 23, ate_rmse_max_m: 0.84}  # measured 0.8537 / 0.5603 / 15 / 0.486
  conf-pred: {mota_min: 0.83, hota_min: 0.57, idsw_max: 16, ate_rmse_max_m: 0.83}  # measured 0.8833 / 0.6241 / 10 / 0.483
  fg3dmot:   {mota_min: 0.83, hota_min: 0.54, idsw_max: 20, ate_rmse_max_m: 1.07}  # measured 0.8805 / 0.5995 / 13 / 0.663
  ab3dmot:   {mota_min: 0.79, hota_min: 0.48, idsw_max: 18, ate_rmse_max_m: 1.80}  # measured 0.8453 / 0.5360 / 11 / 1.223
  separate:  {mota_min: 0.81, hota_min: 0.51, idsw_max: 23, ate_rmse_max_m: 0.76}  # measured 0.8608 / 0.5616 / 15 / 0.429
# END expected
