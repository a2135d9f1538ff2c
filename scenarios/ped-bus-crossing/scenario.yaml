# VRU occlusion (issue 20): pedestrians walk along the sidewalk behind a bus stopped short of a
# signalised junction and cross in front of it, while the ego waits on red in the lane beside the
# bus; others cross towards the bus and walk on behind it. North-south traffic passes in front.
name: ped-bus-crossing
description: Ego waits on red beside a stopped bus; pedestrians walk behind the bus and cross in front of it.
sumo:
  net: vru.net.xml
  routes: bus.rou.xml
ego: ego
duration_s: 40
seed: 41
sensor: hdl64e
scene:
  buildings:
    from_blocks: {setback_m: 4, min_height_m: 8, max_height_m: 20, lot_length_m: 14}
  street_furniture: {pole_spacing_m: 18}
# Cars from PointRCNN's Car detector, pedestrians and cyclists from its Pedestrian and Cyclist
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md).
detector: {profile: pointrcnn, pedestrian_profile: pointrcnn-pedestrian, cyclist_profile: pointrcnn-cyclist}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected
expected:
  frames: 350
# END expected
