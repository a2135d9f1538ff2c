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
# Regression figures of the first 220 frames, measured 2026-12-18 with
# `slammot run dense-grid --method all --frames 220` (seed 51) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 220
  conf:      {mota_min: 0.92, hota_min: 0.74, idsw_max: 5, ate_rmse_max_m: 0.22}  # measured 0.9794 / 0.7925 / 1 / 0.009
  conf-pred: {mota_min: 0.92, hota_min: 0.73, idsw_max: 6, ate_rmse_max_m: 0.22}  # measured 0.9735 / 0.7816 / 2 / 0.009
  fg3dmot:   {mota_min: 0.90, hota_min: 0.65, idsw_max: 18, ate_rmse_max_m: 0.22}  # measured 0.9578 / 0.7072 / 11 / 0.012
  ab3dmot:   {mota_min: 0.87, hota_min: 0.51, idsw_max: 28, ate_rmse_max_m: 0.22}  # measured 0.9245 / 0.5637 / 19 / 0.012
  separate:  {mota_min: 0.92, hota_min: 0.74, idsw_max: 5, ate_rmse_max_m: 0.22}  # measured 0.9794 / 0.7928 / 1 / 0.013
# END expected
