# Urban street lined with parked cars (scene.parked, generated) and terraced houses. Cars in the
# SUMO parking lanes pull out just ahead of the ego and into the oncoming lane; oncoming traffic and
# the van ahead hide stretches of the parked rows as they pass, and the parked cars hide each other.
name: parked-street
description: Urban street lined with parked cars and buildings; oncoming traffic, cars pulling out.
sumo:
  net: street.net.xml
  routes: street.rou.xml
ego: ego
duration_s: 35
seed: 31
sensor: hdl64e
scene:
  buildings:
    polygons: {file: street.poly.xml, type: building}
  # BEGIN generated (by make_scene.py; do not edit by hand)
  obstacles:
    - {position: [-297.14, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-289.84, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-273.74, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-266.79, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-251.66, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-222.68, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-197.93, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-190.30, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-179.34, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-160.91, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-153.48, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-134.75, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-114.54, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-109.33, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-86.86, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-80.53, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-58.63, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-53.01, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-37.65, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-15.70, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [6.26, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [29.10, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [36.09, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [55.85, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [76.63, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [80.93, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [97.28, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [104.84, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [125.69, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [132.56, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [155.51, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [183.90, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [191.12, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [209.25, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [232.77, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [256.86, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [275.38, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [295.59, 7.60], size: [0.30, 0.30, 6.00]}
    - {position: [303.19, 7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-291.99, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-287.38, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-269.48, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-263.70, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-248.45, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-240.86, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-219.14, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-212.75, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-190.80, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-166.31, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-146.93, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-140.01, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-118.39, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-110.95, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-90.25, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-83.75, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [-68.69, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-46.10, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-19.55, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [-13.58, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [5.21, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [12.56, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [24.78, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [53.94, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [60.65, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [79.51, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [99.56, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [126.56, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [150.38, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [168.56, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [175.28, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [197.34, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [216.97, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [223.25, -7.00], size: [0.60, 0.60, 1.10]}
    - {position: [240.67, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [266.80, -7.60], size: [0.30, 0.30, 6.00]}
    - {position: [295.22, -7.60], size: [0.30, 0.30, 6.00]}
  parked:
    - {name: parked_0, class: car, position: [-189.97, -4.80], size: [4.37, 1.77, 1.53], yaw_deg: 0.7}
    - {name: parked_1, class: van, position: [-182.98, -4.53], size: [5.33, 1.98, 2.11], yaw_deg: 0.8}
    - {name: parked_2, class: van, position: [-175.88, -4.78], size: [5.45, 2.00, 2.27], yaw_deg: 1.8}
    - {name: parked_3, class: car, position: [-169.31, -4.53], size: [4.66, 1.77, 1.48], yaw_deg: 0.4}
    - {name: parked_4, class: car, position: [-163.46, -4.76], size: [4.27, 1.76, 1.54], yaw_deg: -0.8}
    - {name: parked_5, class: car, position: [-157.54, -4.98], size: [4.63, 1.79, 1.58], yaw_deg: 0.3}
    - {name: parked_6, class: van, position: [-145.26, -4.62], size: [5.19, 1.98, 2.14], yaw_deg: 1.3}
    - {name: parked_7, class: van, position: [-137.93, -4.56], size: [5.08, 2.05, 2.26], yaw_deg: -1.1}
    - {name: parked_8, class: car, position: [-131.71, -4.65], size: [4.34, 1.83, 1.57], yaw_deg: 1.3}
    - {name: parked_9, class: car, position: [-125.17, -4.71], size: [4.35, 1.76, 1.59], yaw_deg: 0.4}
    - {name: parked_10, class: van, position: [-93.26, -4.75], size: [5.18, 2.03, 2.17], yaw_deg: 1.0}
    - {name: parked_11, class: van, position: [-80.15, -4.57], size: [5.44, 1.99, 2.19], yaw_deg: 0.8}
    - {name: parked_12, class: car, position: [-74.13, -4.65], size: [4.26, 1.79, 1.48], yaw_deg: -1.0}
    - {name: parked_13, class: car, position: [-68.55, -4.57], size: [4.73, 1.81, 1.55], yaw_deg: -1.8}
    - {name: parked_14, class: car, position: [-62.58, -4.53], size: [4.64, 1.83, 1.47], yaw_deg: -0.3}
    - {name: parked_15, class: car, position: [-56.24, -4.72], size: [4.69, 1.77, 1.50], yaw_deg: -1.7}
    - {name: parked_16, class: car, position: [-49.54, -4.80], size: [4.75, 1.85, 1.55], yaw_deg: 0.8}
    - {name: parked_17, class: van, position: [-43.62, -4.76], size: [5.29, 1.99, 2.31], yaw_deg: 0.4}
    - {name: parked_18, class: car, position: [-36.98, -4.96], size: [4.26, 1.82, 1.46], yaw_deg: -1.2}
    - {name: parked_19, class: car, position: [-31.43, -4.51], size: [4.80, 1.78, 1.45], yaw_deg: 0.2}
    - {name: parked_20, class: car, position: [-25.60, -4.91], size: [4.45, 1.80, 1.47], yaw_deg: -1.9}
    - {name: parked_21, class: car, position: [7.24, -4.57], size: [4.66, 1.82, 1.52], yaw_deg: 0.2}
    - {name: parked_22, class: car, position: [19.89, -4.75], size: [4.51, 1.77, 1.55], yaw_deg: -1.6}
    - {name: parked_23, class: van, position: [25.75, -4.75], size: [5.09, 2.00, 2.11], yaw_deg: 1.9}
    - {name: parked_24, class: car, position: [32.47, -4.99], size: [4.49, 1.77, 1.54], yaw_deg: -0.1}
    - {name: parked_25, class: car, position: [39.12, -4.53], size: [4.59, 1.85, 1.47], yaw_deg: 1.6}
    - {name: parked_26, class: van, position: [45.59, -4.64], size: [5.27, 2.05, 2.17], yaw_deg: 1.0}
    - {name: parked_27, class: car, position: [52.28, -4.73], size: [4.74, 1.84, 1.58], yaw_deg: -1.8}
    - {name: parked_28, class: van, position: [58.45, -4.98], size: [5.09, 2.01, 2.34], yaw_deg: 1.0}
    - {name: parked_29, class: car, position: [64.14, -4.97], size: [4.21, 1.84, 1.58], yaw_deg: -0.4}
    - {name: parked_30, class: van, position: [70.95, -4.93], size: [5.23, 1.98, 2.25], yaw_deg: -1.4}
    - {name: parked_31, class: car, position: [114.14, -4.85], size: [4.76, 1.84, 1.60], yaw_deg: 1.4}
    - {name: parked_32, class: car, position: [120.16, -4.65], size: [4.74, 1.79, 1.54], yaw_deg: 0.3}
    - {name: parked_33, class: car, position: [125.83, -4.68], size: [4.68, 1.84, 1.59], yaw_deg: -0.6}
    - {name: parked_34, class: car, position: [131.90, -4.56], size: [4.33, 1.79, 1.50], yaw_deg: 1.2}
    - {name: parked_35, class: car, position: [137.28, -4.58], size: [4.52, 1.83, 1.53], yaw_deg: -1.5}
    - {name: parked_36, class: car, position: [142.94, -4.97], size: [4.51, 1.80, 1.48], yaw_deg: 1.3}
    - {name: parked_37, class: car, position: [149.06, -4.53], size: [4.51, 1.81, 1.51], yaw_deg: -0.6}
    - {name: parked_38, class: car, position: [162.20, -4.96], size: [4.69, 1.84, 1.49], yaw_deg: 1.9}
    - {name: parked_39, class: car, position: [167.99, -4.81], size: [4.56, 1.82, 1.46], yaw_deg: -0.5}
    - {name: parked_40, class: car, position: [174.48, -4.78], size: [4.79, 1.78, 1.44], yaw_deg: 0.4}
    - {name: parked_41, class: van, position: [181.22, -4.93], size: [5.10, 2.03, 2.38], yaw_deg: 0.9}
    - {name: parked_42, class: car, position: [187.56, -4.99], size: [4.61, 1.81, 1.59], yaw_deg: 0.2}
    - {name: parked_43, class: car, position: [-107.57, 4.59], size: [4.45, 1.78, 1.60], yaw_deg: 180.8}
    - {name: parked_44, class: car, position: [-114.34, 4.71], size: [4.71, 1.84, 1.57], yaw_deg: 179.5}
    - {name: parked_45, class: car, position: [-120.29, 4.80], size: [4.54, 1.85, 1.42], yaw_deg: 179.7}
    - {name: parked_46, class: car, position: [-127.07, 4.62], size: [4.63, 1.79, 1.55], yaw_deg: 181.3}
    - {name: parked_47, class: car, position: [-133.20, 4.73], size: [4.33, 1.78, 1.54], yaw_deg: 178.1}
    - {name: parked_48, class: car, position: [-139.08, 4.58], size: [4.79, 1.81, 1.59], yaw_deg: 178.8}
    - {name: parked_49, class: car, position: [-144.76, 4.66], size: [4.37, 1.84, 1.48], yaw_deg: 179.9}
    - {name: parked_50, class: car, position: [-151.47, 4.86], size: [4.79, 1.81, 1.53], yaw_deg: 181.3}
    - {name: parked_51, class: car, position: [-157.05, 4.52], size: [4.26, 1.80, 1.51], yaw_deg: 181.2}
    - {name: parked_52, class: van, position: [-164.09, 4.85], size: [5.49, 1.96, 2.11], yaw_deg: 181.2}
    - {name: parked_53, class: car, position: [-170.37, 4.67], size: [4.20, 1.77, 1.45], yaw_deg: 179.3}
    - {name: parked_54, class: car, position: [-176.77, 4.67], size: [4.46, 1.79, 1.48], yaw_deg: 180.3}
    - {name: parked_55, class: car, position: [-183.19, 4.87], size: [4.21, 1.82, 1.51], yaw_deg: 181.8}
    - {name: parked_56, class: car, position: [-188.43, 4.92], size: [4.34, 1.77, 1.45], yaw_deg: 180.6}
    - {name: parked_57, class: car, position: [-5.53, 4.73], size: [4.68, 1.76, 1.42], yaw_deg: 178.4}
    - {name: parked_58, class: car, position: [-17.95, 4.72], size: [4.34, 1.77, 1.47], yaw_deg: 179.6}
    - {name: parked_59, class: car, position: [-36.90, 4.92], size: [4.55, 1.75, 1.45], yaw_deg: 178.3}
    - {name: parked_60, class: car, position: [-67.79, 4.96], size: [4.65, 1.81, 1.50], yaw_deg: 178.7}
    - {name: parked_61, class: car, position: [92.55, 4.57], size: [4.75, 1.82, 1.45], yaw_deg: 181.4}
    - {name: parked_62, class: car, position: [85.98, 4.85], size: [4.45, 1.76, 1.54], yaw_deg: 181.8}
    - {name: parked_63, class: car, position: [79.42, 4.91], size: [4.27, 1.77, 1.47], yaw_deg: 180.0}
    - {name: parked_64, class: car, position: [73.48, 4.84], size: [4.71, 1.83, 1.60], yaw_deg: 178.9}
    - {name: parked_65, class: car, position: [67.35, 4.98], size: [4.37, 1.76, 1.45], yaw_deg: 179.4}
    - {name: parked_66, class: car, position: [61.73, 4.51], size: [4.68, 1.80, 1.42], yaw_deg: 181.6}
    - {name: parked_67, class: car, position: [54.94, 4.90], size: [4.61, 1.78, 1.55], yaw_deg: 178.3}
    - {name: parked_68, class: van, position: [48.91, 4.97], size: [5.35, 1.96, 2.25], yaw_deg: 181.1}
    - {name: parked_69, class: car, position: [42.22, 4.51], size: [4.32, 1.79, 1.59], yaw_deg: 178.1}
    - {name: parked_70, class: van, position: [36.54, 4.54], size: [5.16, 2.03, 2.34], yaw_deg: 179.7}
    - {name: parked_71, class: car, position: [183.32, 4.68], size: [4.59, 1.79, 1.52], yaw_deg: 179.9}
    - {name: parked_72, class: car, position: [176.95, 4.77], size: [4.29, 1.82, 1.51], yaw_deg: 178.2}
    - {name: parked_73, class: car, position: [171.16, 4.59], size: [4.74, 1.76, 1.50], yaw_deg: 179.7}
    - {name: parked_74, class: car, position: [164.84, 4.59], size: [4.55, 1.81, 1.45], yaw_deg: 180.0}
    - {name: parked_75, class: car, position: [159.28, 4.57], size: [4.57, 1.85, 1.52], yaw_deg: 180.3}
    - {name: parked_76, class: car, position: [146.42, 4.95], size: [4.71, 1.78, 1.49], yaw_deg: 180.0}
    - {name: parked_77, class: car, position: [111.52, 4.85], size: [4.74, 1.80, 1.52], yaw_deg: 181.0}
  # END generated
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
# Regression figures of the first 150 frames, measured 2026-12-18 with
# `slammot run parked-street --method all --frames 150` (seed 31) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 150
  conf:      {mota_min: 0.81, hota_min: 0.60, idsw_max: 14, ate_rmse_max_m: 0.22}  # measured 0.8627 / 0.6516 / 8 / 0.012
  conf-pred: {mota_min: 0.81, hota_min: 0.58, idsw_max: 10, ate_rmse_max_m: 0.22}  # measured 0.8645 / 0.6389 / 5 / 0.012
  fg3dmot:   {mota_min: 0.74, hota_min: 0.49, idsw_max: 65, ate_rmse_max_m: 0.22}  # measured 0.7939 / 0.5488 / 47 / 0.013
  ab3dmot:   {mota_min: 0.73, hota_min: 0.38, idsw_max: 140, ate_rmse_max_m: 0.23}  # measured 0.7860 / 0.4359 / 105 / 0.020
  separate:  {mota_min: 0.81, hota_min: 0.60, idsw_max: 14, ate_rmse_max_m: 0.23}  # measured 0.8627 / 0.6516 / 8 / 0.020
# END expected
