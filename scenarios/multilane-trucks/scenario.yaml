# Three-lane arterial: the ego pulls out from behind a truck and overtakes a column of trucks in
# the middle lane; cars in the far lane beside the trucks drop out of view behind them one by one
# and reappear in the gaps. Oncoming trucks do the same to the cars beyond them.
name: multilane-trucks
description: 3-lane arterial; trucks in the middle lane hide cars in the far lane while the ego overtakes.
sumo:
  net: arterial.net.xml
  routes: arterial.rou.xml
ego: ego
duration_s: 40
seed: 23
sensor: hdl64e
scene:
  buildings:
    polygons: {file: arterial.poly.xml, type: building}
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
# `slammot run multilane-trucks --method all --frames 200` (seed 23) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 200
  conf:      {mota_min: 0.91, hota_min: 0.72, idsw_max: 7, ate_rmse_max_m: 0.25}  # measured 0.9680 / 0.7795 / 3 / 0.035
  conf-pred: {mota_min: 0.91, hota_min: 0.72, idsw_max: 7, ate_rmse_max_m: 0.26}  # measured 0.9680 / 0.7733 / 3 / 0.043
  fg3dmot:   {mota_min: 0.91, hota_min: 0.70, idsw_max: 10, ate_rmse_max_m: 0.26}  # measured 0.9602 / 0.7597 / 5 / 0.045
  ab3dmot:   {mota_min: 0.86, hota_min: 0.54, idsw_max: 27, ate_rmse_max_m: 0.25}  # measured 0.9160 / 0.5935 / 18 / 0.033
  separate:  {mota_min: 0.91, hota_min: 0.72, idsw_max: 7, ate_rmse_max_m: 0.25}  # measured 0.9680 / 0.7793 / 3 / 0.032
# END expected
