# Smoke test: 10 s on a straight road, a few vehicles, one occluder (the truck ahead of the ego).
name: smoke
description: Ego follows a truck that hides the car ahead; one overtaker, two oncoming vehicles.
sumo:
  net: smoke.net.xml
  routes: smoke.rou.xml
ego: ego
duration_s: 10
seed: 7
sensor: hdl64e
scene:
  buildings:
    list:
      - {footprint: [[-60, 14], [40, 14], [40, 30], [-60, 30]], height_m: 12}
      - {footprint: [[-150, -16], [-118, -16], [-118, -30], [-150, -30]], height_m: 9}
      - {footprint: [[-112, -14], [-80, -14], [-80, -28], [-112, -28]], height_m: 15}
      - {footprint: [[-72, -17], [-30, -17], [-30, -30], [-72, -30]], height_m: 7}
      - {footprint: [[-22, -15], [20, -15], [20, -32], [-22, -32]], height_m: 11}
  street_furniture: {pole_spacing_m: 18}
  obstacles:
    - {position: [30, -9], size: [3.0, 0.6, 1.0], yaw_deg: 0}
  parked:
    - {name: parked_van, class: van, position: [-60, -8.2], size: [5.2, 2.0, 2.2], yaw_deg: 0}
detector: {profile: pvrcnn}
# beta of Sigma_j = Gamma (1 - c_det) beta: the paper's 80 suits its detector on KITTI, and beta
# "can vary depending on the detector and the dataset" (Sec. III-D); the emulator's confidences
# (median 0.93 on true positives) want 20 (scenarios/studies/beta.yaml, eval/BENCHMARKS.md).
# report_min_mean_confidence 0: the emulator gives true but occluded parked cars mean c_det
# below 0.7, which PointRCNN's true tracks on KITTI never have (eval/BENCHMARKS.md, session 4):
# with the KITTI rule parked-street conf MOTA (150 frames) falls 0.83 -> 0.72. A bench-fidelity gap, not a
# tracker setting to tune; until the emulator's scores follow PointRCNN's, the rule stays off here.
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 100 frames, measured 2026-12-18 with
# `slammot run smoke --method all --frames 100` (seed 7) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 100
  conf:      {mota_min: 0.93, hota_min: 0.78, idsw_max: 3, ate_rmse_max_m: 0.24}  # measured 0.9821 / 0.8385 / 0 / 0.023
  conf-pred: {mota_min: 0.93, hota_min: 0.78, idsw_max: 3, ate_rmse_max_m: 0.24}  # measured 0.9821 / 0.8339 / 0 / 0.028
  fg3dmot:   {mota_min: 0.92, hota_min: 0.77, idsw_max: 5, ate_rmse_max_m: 0.24}  # measured 0.9701 / 0.8214 / 1 / 0.028
  ab3dmot:   {mota_min: 0.86, hota_min: 0.55, idsw_max: 11, ate_rmse_max_m: 0.24}  # measured 0.9104 / 0.6032 / 6 / 0.026
  separate:  {mota_min: 0.93, hota_min: 0.78, idsw_max: 3, ate_rmse_max_m: 0.24}  # measured 0.9821 / 0.8384 / 0 / 0.024
# END expected
