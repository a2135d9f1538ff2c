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
# Regression figures of the first 200 frames, measured 2026-12-18 with
# `slammot run intersection-occlusion --method all --frames 200` (seed 11) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 200
  conf:      {mota_min: 0.88, hota_min: 0.71, idsw_max: 7, ate_rmse_max_m: 0.23}  # measured 0.9347 / 0.7691 / 3 / 0.020
  conf-pred: {mota_min: 0.88, hota_min: 0.70, idsw_max: 9, ate_rmse_max_m: 0.23}  # measured 0.9380 / 0.7570 / 4 / 0.020
  fg3dmot:   {mota_min: 0.84, hota_min: 0.64, idsw_max: 27, ate_rmse_max_m: 0.23}  # measured 0.8955 / 0.6963 / 18 / 0.020
  ab3dmot:   {mota_min: 0.84, hota_min: 0.54, idsw_max: 24, ate_rmse_max_m: 0.23}  # measured 0.8934 / 0.5920 / 16 / 0.020
  separate:  {mota_min: 0.88, hota_min: 0.71, idsw_max: 7, ate_rmse_max_m: 0.23}  # measured 0.9347 / 0.7690 / 3 / 0.020
# END expected
