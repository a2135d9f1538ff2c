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
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md), with the persistent phantoms of
# each class on and the i.i.d. clutter cut to the singletons left once chains of two or more frames
# are phantoms (chain births minus multi-frame chain births per frame, `scripts/kitti-detector-stats`,
# train-minus-val: car 1.38, pedestrian 0.75, cyclist 0.31, in the camera view; the profiles draw them
# x 360 / 80 per sweep; docs/detector-false-positives.md).
detector:
  profile: pointrcnn
  fp_rate_per_frame: 1.38
  pedestrian_profile: {base: pointrcnn-pedestrian, fp_rate_per_frame: 0.75}
  cyclist_profile: {base: pointrcnn-cyclist, fp_rate_per_frame: 0.31}
  persistent_false_positives: {enabled: true}
# The tracker runs with its own defaults, as on the KITTI replay (beta 80, report rule 0.7): the
# emulator hands it c_det = sigmoid(raw) for PointRCNN's logits, the confidence the replay gives
# the same raw score (docs/simulation.md, "Scores"), so nothing is re-tuned for the bench.
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected (written by scripts/measure-expected; the regression test reads it)
# Regression figures of the first 250 frames, measured 2026-12-17 with
# `slammot run cyclist-truck-turn --method all --frames 250` (seed 43) (LiDAR odometry):
# measured MOTA/HOTA - 0.05, IDSW x 1.3 + 3, ATE RMSE x 1.3 + 0.2 m; past one is a regression.
expected:
  frames: 250
  conf:      {mota_min: -0.20, hota_min: 0.40, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -0.1492 / 0.4593 / 3 / 0.026
  conf-pred: {mota_min: -1.24, hota_min: 0.32, idsw_max: 6, ate_rmse_max_m: 0.24}  # measured -1.1864 / 0.3762 / 2 / 0.028
  fg3dmot:   {mota_min: -0.08, hota_min: 0.41, idsw_max: 10, ate_rmse_max_m: 0.24}  # measured -0.0280 / 0.4630 / 5 / 0.026
  ab3dmot:   {mota_min: -0.67, hota_min: 0.27, idsw_max: 29, ate_rmse_max_m: 0.24}  # measured -0.6178 / 0.3285 / 20 / 0.026
  separate:  {mota_min: -0.20, hota_min: 0.40, idsw_max: 7, ate_rmse_max_m: 0.24}  # measured -0.1492 / 0.4593 / 3 / 0.025
  classes:
    car:
      conf:      {mota_min: -1.16, hota_min: 0.40, idsw_max: 5}  # measured -1.1010 / 0.4565 / 1
      conf-pred: {mota_min: -3.03, hota_min: 0.31, idsw_max: 3}  # measured -2.9732 / 0.3611 / 0
      fg3dmot:   {mota_min: -0.74, hota_min: 0.44, idsw_max: 3}  # measured -0.6866 / 0.4927 / 0
      ab3dmot:   {mota_min: -1.83, hota_min: 0.28, idsw_max: 7}  # measured -1.7732 / 0.3353 / 3
      separate:  {mota_min: -1.16, hota_min: 0.40, idsw_max: 5}  # measured -1.1010 / 0.4566 / 1
    pedestrian:
      conf:      {mota_min: 0.03, hota_min: 0.30, idsw_max: 3}  # measured 0.0885 / 0.3589 / 0
      conf-pred: {mota_min: -1.02, hota_min: 0.23, idsw_max: 3}  # measured -0.9646 / 0.2816 / 0
      fg3dmot:   {mota_min: -0.16, hota_min: 0.24, idsw_max: 5}  # measured -0.1062 / 0.2997 / 1
      ab3dmot:   {mota_min: -0.76, hota_min: 0.10, idsw_max: 13}  # measured -0.7035 / 0.1515 / 7
      separate:  {mota_min: 0.03, hota_min: 0.30, idsw_max: 3}  # measured 0.0885 / 0.3583 / 0
    cyclist:
      conf:      {mota_min: 0.67, hota_min: 0.45, idsw_max: 6}  # measured 0.7207 / 0.5052 / 2
      conf-pred: {mota_min: 0.50, hota_min: 0.42, idsw_max: 6}  # measured 0.5544 / 0.4710 / 2
      fg3dmot:   {mota_min: 0.64, hota_min: 0.43, idsw_max: 9}  # measured 0.6908 / 0.4811 / 4
      ab3dmot:   {mota_min: 0.56, hota_min: 0.35, idsw_max: 16}  # measured 0.6183 / 0.4063 / 10
      separate:  {mota_min: 0.67, hota_min: 0.45, idsw_max: 6}  # measured 0.7207 / 0.5050 / 2
# END expected
