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
# The tracker runs with its own defaults, as on the KITTI replay (beta 80, report rule 0.7): the
# emulator hands it c_det = sigmoid(raw) for PointRCNN's logits, the confidence the replay gives
# the same raw score (docs/simulation.md, "Scores"), so nothing is re-tuned for the bench.
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 150 frames, measured 2026-12-18 with
# `slammot run roundabout --method all --frames 150` (seed 41) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 150
  conf:      {mota_min: -0.17, hota_min: 0.42, idsw_max: 5, ate_rmse_max_m: 0.27}  # measured -0.1138 / 0.4791 / 1 / 0.050
  conf-pred: {mota_min: -0.69, hota_min: 0.37, idsw_max: 5, ate_rmse_max_m: 0.27}  # measured -0.6343 / 0.4229 / 1 / 0.053
  fg3dmot:   {mota_min: -0.18, hota_min: 0.42, idsw_max: 5, ate_rmse_max_m: 0.27}  # measured -0.1244 / 0.4765 / 1 / 0.049
  ab3dmot:   {mota_min: -0.73, hota_min: 0.31, idsw_max: 10, ate_rmse_max_m: 0.27}  # measured -0.6753 / 0.3619 / 5 / 0.049
  separate:  {mota_min: -0.17, hota_min: 0.42, idsw_max: 5, ate_rmse_max_m: 0.27}  # measured -0.1138 / 0.4792 / 1 / 0.048
# END expected
