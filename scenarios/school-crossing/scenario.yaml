# VRU occlusion (issue 20): school run at a signalised junction. The ego waits on red in the left
# lane beside a queued van and car while a crowd of children and parents walks along the sidewalk
# behind the queue and crosses in front of it, children crossing the other way meet them on the
# crossing, and adults cross the north arm; north-south traffic passes in front.
name: school-crossing
description: Ego waits on red beside a queue; a crowd of children and parents crosses in front of it.
sumo:
  net: vru.net.xml
  routes: school.rou.xml
ego: ego
duration_s: 40
seed: 47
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
