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
# detectors (profiles measured on KITTI val, eval/BENCHMARKS.md).
detector: {profile: pointrcnn, pedestrian_profile: pointrcnn-pedestrian, cyclist_profile: pointrcnn-cyclist}
tracker: {beta: 20, report_min_mean_confidence: 0}
evaluation: {iou_threshold: 0.25, min_points_on_object: 5}

# BEGIN expected
expected:
  frames: 250
# END expected
